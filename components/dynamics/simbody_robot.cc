#include "dynamics/simbody_robot.h"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "dynamics/simbody_robot_internals.h"

namespace mindstep::dynamics {
namespace {

using robot::JointInfo;

SimTK::Vec3 to_vec3(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

Eigen::Vector3d to_eigen(const SimTK::Vec3& v) { return {v[0], v[1], v[2]}; }

SimTK::Rotation to_rotation(const Eigen::Matrix3d& R) {
  SimTK::Mat33 m;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) m(i, j) = R(i, j);
  }
  return SimTK::Rotation(m);  // re-orthonormalises, which absorbs rounding in the URDF rpy
}

SimTK::Transform to_transform(const Eigen::Isometry3d& X) {
  return SimTK::Transform(to_rotation(X.linear()), to_vec3(X.translation()));
}

Eigen::Isometry3d to_isometry(const SimTK::Transform& X) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) out.linear()(i, j) = X.R()[i][j];
    out.translation()[i] = X.p()[i];
  }
  return out;
}

// Mass properties about the body origin, in the body frame.
struct BodyInertia {
  double mass = 0.0;
  Eigen::Vector3d first_moment = Eigen::Vector3d::Zero();  // sum m*c
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();       // about the body origin
};

std::string describe(const robot::RobotModel& m) {
  std::string where = "robot '" + m.name + "'";
  if (!m.urdf_path.empty()) where += " (" + m.urdf_path.string() + ")";
  return where;
}

// Adds a URDF <inertial> of a link whose frame is X_BL in the body frame. Validates the inertia.
void add_link_inertia(const robot::RobotModel& model, const urdf::Link& link,
                      const Eigen::Isometry3d& X_BL, BodyInertia& body) {
  if (!link.inertial) return;
  const urdf::Inertial& in = *link.inertial;
  const std::string where = describe(model) + ": link '" + link.name + "' <inertial>";
  if (!std::isfinite(in.mass) || in.mass < 0.0) {
    throw std::invalid_argument(where + ": mass " + std::to_string(in.mass) +
                                " kg (expected a finite value >= 0)");
  }
  Eigen::Matrix3d Ic;
  Ic << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  if (!Ic.allFinite()) throw std::invalid_argument(where + ": non-finite inertia");
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(Ic);
  const Eigen::Vector3d p = eig.eigenvalues();
  const double scale = std::max(1e-12, p.cwiseAbs().maxCoeff());
  const double tol = 1e-9 * scale;
  if (p.minCoeff() < -tol || p[0] + p[1] < p[2] - tol || p[0] + p[2] < p[1] - tol ||
      p[1] + p[2] < p[0] - tol) {
    std::ostringstream msg;
    msg << where << ": inertia is not physical (principal moments " << p.transpose()
        << " kg·m² must be >= 0 and satisfy the triangle inequality)";
    throw std::invalid_argument(msg.str());
  }
  if (in.mass == 0.0 && scale > 1e-12) {
    throw std::invalid_argument(where + ": zero mass with a non-zero inertia");
  }
  double qx, qy, qz, qw;
  in.origin.rotation.getQuaternion(qx, qy, qz, qw);
  const Eigen::Quaterniond q_li(qw, qx, qy, qz);
  const Eigen::Matrix3d R_bi = X_BL.linear() * q_li.normalized().toRotationMatrix();
  const Eigen::Vector3d c =
      X_BL * Eigen::Vector3d(in.origin.position.x, in.origin.position.y, in.origin.position.z);
  const Eigen::Matrix3d I_c_body = R_bi * Ic * R_bi.transpose();
  body.mass += in.mass;
  body.first_moment += in.mass * c;
  body.inertia +=
      I_c_body + in.mass * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
}

Eigen::Isometry3d joint_motion(const JointInfo& j, double q) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  if (j.type == JointInfo::Type::Prismatic) {
    X.translation() = j.axis * q;
  } else if (j.type != JointInfo::Type::Fixed) {
    X.linear() = Eigen::AngleAxisd(q, j.axis.normalized()).toRotationMatrix();
  }
  return X;
}

void validate_options(const SimbodyRobotOptions& o) {
  if (!o.gravity.allFinite()) {
    throw std::invalid_argument("SimbodyRobotOptions.gravity: must be finite");
  }
  if (!(o.time_step > 0.0) || !std::isfinite(o.time_step)) {
    throw std::invalid_argument("SimbodyRobotOptions.time_step: " + std::to_string(o.time_step) +
                                " s (expected > 0)");
  }
  if (!(o.limit_stiffness > 0.0)) {
    throw std::invalid_argument("SimbodyRobotOptions.limit_stiffness: " +
                                std::to_string(o.limit_stiffness) + " (expected > 0)");
  }
  if (!(o.limit_damping_ratio >= 0.0)) {
    throw std::invalid_argument("SimbodyRobotOptions.limit_damping_ratio: " +
                                std::to_string(o.limit_damping_ratio) + " (expected >= 0)");
  }
  if (!(o.friction_velocity > 0.0)) {
    throw std::invalid_argument("SimbodyRobotOptions.friction_velocity: " +
                                std::to_string(o.friction_velocity) + " rad/s (expected > 0)");
  }
  if (!(o.massless_link_mass >= 0.0)) {
    throw std::invalid_argument("SimbodyRobotOptions.massless_link_mass: " +
                                std::to_string(o.massless_link_mass) + " kg (expected >= 0)");
  }
}

// The URDF is there and has only joint types the Simbody model supports.
void check_joint_types(const robot::RobotModel& m, const std::string& where) {
  if (!m.urdf) throw std::invalid_argument(where + ": RobotModel.urdf is null");
  for (const auto& [name, joint] : m.urdf->joints_) {
    if (!joint) continue;
    if (joint->type == urdf::Joint::FLOATING || joint->type == urdf::Joint::PLANAR) {
      throw std::invalid_argument(
          where + ": joint '" + name + "' has type " +
          (joint->type == urdf::Joint::FLOATING ? "floating" : "planar") +
          ", which the Simbody model does not support (revolute, continuous, prismatic and fixed "
          "joints only; the base is always free)");
    }
    if (joint->type == urdf::Joint::UNKNOWN) {
      throw std::invalid_argument(where + ": joint '" + name + "' has an unknown type");
    }
  }
}

// The kinematic tree of RobotModel::joints (pointers into it), checked to be a tree.
struct JointTree {
  std::unordered_map<std::string, const JointInfo*> parent_joint;
  std::unordered_map<std::string, std::vector<const JointInfo*>> child_joints;
  std::unordered_map<std::string, const JointInfo*> joint_by_name;
  std::string root;
};

JointTree joint_tree(const robot::RobotModel& m, const std::string& where) {
  JointTree tree;
  for (const JointInfo& j : m.joints) {
    if (!m.urdf->getLink(j.parent_link)) {
      throw std::invalid_argument(where + ": joint '" + j.name + "': unknown parent link '" +
                                  j.parent_link + "'");
    }
    if (!m.urdf->getLink(j.child_link)) {
      throw std::invalid_argument(where + ": joint '" + j.name + "': unknown child link '" +
                                  j.child_link + "'");
    }
    if (!tree.parent_joint.emplace(j.child_link, &j).second) {
      throw std::invalid_argument(where + ": link '" + j.child_link +
                                  "' is the child of two joints ('" +
                                  tree.parent_joint[j.child_link]->name + "' and '" + j.name +
                                  "'); kinematic loops are not supported");
    }
    tree.child_joints[j.parent_link].push_back(&j);
    tree.joint_by_name[j.name] = &j;
    if (j.type != JointInfo::Type::Fixed && !(j.axis.norm() > 0.5)) {
      throw std::invalid_argument(where + ": joint '" + j.name + "': axis must be a unit vector");
    }
  }
  tree.root = m.root_link();
  if (tree.parent_joint.count(tree.root)) {
    throw std::invalid_argument(where + ": root link '" + tree.root + "' has a parent joint");
  }
  return tree;
}

// Index in actuated_joints of each actuated joint, checked to be exactly the movable joints that
// are not mimic joints, and to be what every mimic joint follows.
std::unordered_map<std::string, int> actuated_indices(const robot::RobotModel& m,
                                                      const JointTree& tree,
                                                      const std::string& where) {
  std::unordered_map<std::string, int> actuated;
  for (std::size_t i = 0; i < m.actuated_joints.size(); ++i) {
    const std::string& name = m.actuated_joints[i];
    const auto it = tree.joint_by_name.find(name);
    if (it == tree.joint_by_name.end()) {
      throw std::invalid_argument(where + ": actuated joint '" + name + "' is not in the URDF");
    }
    if (it->second->type == JointInfo::Type::Fixed || it->second->mimic) {
      throw std::invalid_argument(where + ": actuated joint '" + name +
                                  "' is fixed or a mimic joint");
    }
    actuated[name] = static_cast<int>(i);
  }
  for (const JointInfo& j : m.joints) {
    if (j.type == JointInfo::Type::Fixed) continue;
    if (j.mimic) {
      if (!actuated.count(j.mimic->joint)) {
        throw std::invalid_argument(where + ": mimic joint '" + j.name + "' follows '" +
                                    j.mimic->joint +
                                    "', which is not an independent (actuated) joint");
      }
    } else if (!actuated.count(j.name)) {
      throw std::invalid_argument(where + ": movable joint '" + j.name +
                                  "' is missing from actuated_joints");
    }
  }
  return actuated;
}

SimTK::MassProperties mass_properties(const BodyInertia& b) {
  if (b.mass <= 0.0) return SimTK::MassProperties(0.0, SimTK::Vec3(0), SimTK::Inertia(0));
  SimTK::Mat33 I;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) I(r, c) = 0.5 * (b.inertia(r, c) + b.inertia(c, r));
  }
  return SimTK::MassProperties(b.mass, to_vec3(b.first_moment / b.mass), SimTK::Inertia(I));
}

struct Coupling {  // u_tree[tree_u] += coefficient * nu[wire]
  int tree_u;
  int wire;
  double coefficient;
};

struct MimicCoordinate {
  SimTK::QIndex q;
  int master;  // actuated index
  double multiplier, offset;
};

}  // namespace

// The Simbody objects and everything typed by them (hidden from simbody_robot.h, so that its
// includers do not parse Simbody). Members in the order they had in SimbodyRobot: the system
// outlives the working state and the force elements it owns.
struct SimbodyRobot::Impl {
  explicit Impl(const Eigen::Vector3d& gravity)
      : matter_(system_), forces_(system_), gravity_(to_vec3(gravity)) {}

  void map_to_wire(const SimTK::Vector& tree, Eigen::Ref<Eigen::VectorXd> wire) const;
  void update_gravity_body_forces() const;
  // residual_ = M_tree udot_tree_ + C - gravity (tree, ignoring constraints).
  void inverse_dynamics_tree() const;

  SimTK::MultibodySystem system_;
  SimTK::SimbodyMatterSubsystem matter_;
  SimTK::GeneralForceSubsystem forces_;
  SimTK::Force::DiscreteForces torques_;
  JointForcesImpl* joint_forces_ = nullptr;  // owned by the force subsystem
  SimTK::MobilizedBodyIndex base_body_;
  SimTK::State state_;
  SimTK::Vec3 gravity_;  // SimbodyRobotOptions::gravity

  std::vector<LinkFrame> link_frames_;
  std::vector<SimTK::MobilizedBodyIndex> joint_body_;  // mobilizer of actuated joint j
  std::vector<SimTK::QIndex> joint_q_;
  std::vector<SimTK::UIndex> joint_u_;
  std::vector<MimicCoordinate> mimic_q_;
  std::vector<Coupling> couplings_;
  SimTK::QIndex base_q_;
  SimTK::UIndex base_u_;
  int nu_tree_ = 0;

  // Workspaces (sized once).
  mutable SimTK::Matrix M_tree_;
  mutable SimTK::Matrix J_tree_;
  mutable SimTK::Matrix Jcom_tree_;
  mutable SimTK::Vector residual_;
  mutable SimTK::Vector udot_tree_;
  mutable SimTK::Vector mobility_torques_;
  SimTK::Vector empty_;  // "no applied mobility forces"
  mutable SimTK::Vector_<SimTK::SpatialVec> gravity_body_forces_;
  mutable SimTK::Vector row_tree_;  // frame_jacobian_row, tree order
  SimTK::Array_<SimTK::MobilizedBodyIndex> mass_bodies_;
  SimTK::Array_<SimTK::Vec3> mass_centers_;
  std::vector<double> body_masses_;  // per entry of mass_bodies_
};

void SimbodyRobot::Impl::map_to_wire(const SimTK::Vector& tree,
                                     Eigen::Ref<Eigen::VectorXd> wire) const {
  wire.setZero();
  for (const Coupling& c : couplings_) wire[c.wire] += c.coefficient * tree[c.tree_u];
}

void SimbodyRobot::Impl::update_gravity_body_forces() const {
  const SimTK::Vec3& g = gravity_;
  for (std::size_t k = 0; k < mass_bodies_.size(); ++k) {
    const SimTK::MobilizedBody& mob = matter_.getMobilizedBody(mass_bodies_[k]);
    const SimTK::Vec3 f = body_masses_[k] * g;
    const SimTK::Vec3 r = mob.getBodyRotation(state_) * mass_centers_[k];
    gravity_body_forces_[mass_bodies_[k]] = SimTK::SpatialVec(r % f, f);
  }
}

void SimbodyRobot::Impl::inverse_dynamics_tree() const {
  update_gravity_body_forces();
  matter_.calcResidualForceIgnoringConstraints(state_, empty_, gravity_body_forces_, udot_tree_,
                                               residual_);
}

// A body group: links welded together (fixed and locked-mimic joints) into one Simbody body.
struct SimbodyRobot::BodyGroup {
  std::string link;  // link whose frame is the body frame
  int parent = -1;   // parent group
  const JointInfo* joint = nullptr;
  Eigen::Isometry3d X_PL = Eigen::Isometry3d::Identity();  // joint's parent link in parent body
  BodyInertia inertia;
  std::vector<int> children;
  SimTK::MobilizedBodyIndex mobod;
};

SimbodyRobot::SimbodyRobot(const robot::RobotModel& model, const SimbodyRobotOptions& options,
                           const ForceInstaller& install_forces)
    : model_(model), options_(options), impl_(std::make_unique<Impl>(options.gravity)) {
  build(install_forces);
}

SimbodyRobot::~SimbodyRobot() = default;

const LinkFrame& SimbodyRobot::link_frame(int link) const { return impl_->link_frames_.at(link); }

void SimbodyRobot::get_state(FloatingBaseState& out) const { from_simbody(impl_->state_, out); }

const SimTK::MultibodySystem& SimbodyRobot::system() const { return impl_->system_; }

const SimTK::SimbodyMatterSubsystem& SimbodyRobot::matter() const { return impl_->matter_; }

const SimTK::State& SimbodyRobot::state() const { return impl_->state_; }

SimTK::State& SimbodyRobot::upd_state() { return impl_->state_; }

SimTK::UIndex SimbodyRobot::joint_u_index(int j) const { return impl_->joint_u_[j]; }

SimTK::QIndex SimbodyRobot::joint_q_index(int j) const { return impl_->joint_q_[j]; }

void SimbodyRobot::build(const ForceInstaller& install_forces) {
  const robot::RobotModel& m = model_;
  const std::string where = describe(m);
  validate_options(options_);
  check_joint_types(m, where);

  // ---- tree ----
  const JointTree tree = joint_tree(m, where);
  const std::unordered_map<std::string, int> actuated = actuated_indices(m, tree, where);
  joint_names_ = m.actuated_joints;
  const int n = num_joints();

  // ---- body groups ----
  std::vector<LinkPlacement> link_group;
  std::vector<BodyGroup> groups = group_links(tree.child_joints, tree.root, link_group);
  give_massless_bodies_mass(groups);

  add_bodies(groups, link_group);
  add_mimic_constraints(groups);
  add_forces(install_forces);
  impl_->system_.realizeTopology();
  impl_->state_ = impl_->system_.getDefaultState();
  impl_->system_.realizeModel(impl_->state_);
  impl_->nu_tree_ = impl_->state_.getNU();

  map_indices(groups, actuated);
  set_passive_joint_forces(groups, actuated);
  size_workspaces(groups);
  set_state(FloatingBaseState::zero(n));
}

std::vector<SimbodyRobot::BodyGroup> SimbodyRobot::group_links(
    const ChildJoints& child_joints, const std::string& root,
    std::vector<LinkPlacement>& link_group) {
  const robot::RobotModel& m = model_;
  const std::string where = describe(m);
  std::vector<BodyGroup> groups;
  const auto merged = [&](const JointInfo& j) {
    return j.type == JointInfo::Type::Fixed || (j.mimic && options_.mimic_mode == MimicMode::Lock);
  };
  // Depth-first in URDF document order: parents always get their body before their children.
  std::function<void(const std::string&, int, const Eigen::Isometry3d&)> visit =
      [&](const std::string& link, int group, const Eigen::Isometry3d& X_BL) {
        const urdf::LinkConstSharedPtr ulink = m.urdf->getLink(link);
        if (link_lookup_.count(link)) {
          throw std::invalid_argument(where + ": link '" + link + "' visited twice");
        }
        link_lookup_[link] = static_cast<int>(link_names_.size());
        link_names_.push_back(link);
        link_group.emplace_back(group, X_BL);
        add_link_inertia(m, *ulink, X_BL, groups[group].inertia);
        const auto it = child_joints.find(link);
        if (it == child_joints.end()) return;
        for (const JointInfo* j : it->second) {
          if (merged(*j)) {
            const double q_lock = j->mimic ? j->mimic->offset : 0.0;
            visit(j->child_link, group, X_BL * j->origin * joint_motion(*j, q_lock));
          } else {
            BodyGroup g;
            g.link = j->child_link;
            g.parent = group;
            g.joint = j;
            g.X_PL = X_BL;
            groups.push_back(std::move(g));
            const int child = static_cast<int>(groups.size()) - 1;
            groups[group].children.push_back(child);
            visit(j->child_link, child, Eigen::Isometry3d::Identity());
          }
        }
      };
  BodyGroup root_group;
  root_group.link = root;
  groups.push_back(root_group);
  visit(root, 0, Eigen::Isometry3d::Identity());
  return groups;
}

void SimbodyRobot::give_massless_bodies_mass(std::vector<BodyGroup>& groups) const {
  // Massless bodies: allowed when something massive hangs below them (Simbody's articulated
  // inertias stay regular); otherwise they need a substitute mass or are an error.
  std::vector<double> subtree_mass(groups.size(), 0.0);
  for (int g = static_cast<int>(groups.size()) - 1; g >= 0; --g) {
    subtree_mass[g] += groups[g].inertia.mass;
    if (groups[g].parent >= 0) subtree_mass[groups[g].parent] += subtree_mass[g];
  }
  for (std::size_t g = 0; g < groups.size(); ++g) {
    if (groups[g].inertia.mass > 0.0 || subtree_mass[g] - groups[g].inertia.mass > 0.0) continue;
    if (options_.massless_link_mass <= 0.0) {
      throw std::invalid_argument(
          describe(model_) + ": link '" + groups[g].link + "' is moved by " +
          (groups[g].joint ? "joint '" + groups[g].joint->name + "'"
                           : std::string("the free base")) +
          " but neither it nor anything below it has mass; give it an <inertial> or set "
          "SimbodyRobotOptions.massless_link_mass");
    }
    const double mass = options_.massless_link_mass;
    groups[g].inertia.mass = mass;
    groups[g].inertia.inertia = Eigen::Matrix3d::Identity() * (0.4 * mass * 0.01 * 0.01);
  }
}

void SimbodyRobot::add_bodies(std::vector<BodyGroup>& groups,
                              const std::vector<LinkPlacement>& link_group) {
  // ---- Simbody bodies and mobilizers ----
  for (std::size_t g = 0; g < groups.size(); ++g) {
    BodyGroup& grp = groups[g];
    const SimTK::Body::Rigid body(mass_properties(grp.inertia));
    total_mass_ += grp.inertia.mass;
    if (g == 0) {
      SimTK::MobilizedBody::Free base(impl_->matter_.Ground(), SimTK::Transform(), body,
                                      SimTK::Transform());
      grp.mobod = base.getMobilizedBodyIndex();
      impl_->base_body_ = grp.mobod;
      continue;
    }
    const JointInfo& j = *grp.joint;
    SimTK::MobilizedBody& parent = impl_->matter_.updMobilizedBody(groups[grp.parent].mobod);
    const Eigen::Vector3d axis = j.axis.normalized();
    if (j.type == JointInfo::Type::Prismatic) {
      const SimTK::Rotation R(SimTK::UnitVec3(to_vec3(axis)), SimTK::XAxis);
      const SimTK::Transform X_PF = to_transform(grp.X_PL * j.origin) * SimTK::Transform(R);
      SimTK::MobilizedBody::Slider mob(parent, X_PF, body, SimTK::Transform(R));
      grp.mobod = mob.getMobilizedBodyIndex();
    } else {
      const SimTK::Rotation R(SimTK::UnitVec3(to_vec3(axis)), SimTK::ZAxis);
      const SimTK::Transform X_PF = to_transform(grp.X_PL * j.origin) * SimTK::Transform(R);
      SimTK::MobilizedBody::Pin mob(parent, X_PF, body, SimTK::Transform(R));
      grp.mobod = mob.getMobilizedBodyIndex();
    }
  }
  impl_->link_frames_.reserve(link_group.size());
  for (const auto& [group, X_BL] : link_group) {
    impl_->link_frames_.push_back(LinkFrame{groups[group].mobod, to_transform(X_BL)});
  }
}

void SimbodyRobot::add_mimic_constraints(const std::vector<BodyGroup>& groups) {
  // Mimic couplings q_mimic - multiplier*q_master - offset = 0.
  std::unordered_map<std::string, SimTK::MobilizedBodyIndex> joint_mobod;
  for (const BodyGroup& g : groups) {
    if (g.joint) joint_mobod[g.joint->name] = g.mobod;
  }
  for (const BodyGroup& g : groups) {
    if (!g.joint || !g.joint->mimic) continue;
    SimTK::Vector coefficients(3);
    coefficients[0] = -g.joint->mimic->multiplier;
    coefficients[1] = 1.0;
    coefficients[2] = -g.joint->mimic->offset;
    const std::vector<SimTK::MobilizedBodyIndex> bodies{joint_mobod.at(g.joint->mimic->joint),
                                                        g.mobod};
    const std::vector<SimTK::MobilizerQIndex> coords{SimTK::MobilizerQIndex(0),
                                                     SimTK::MobilizerQIndex(0)};
    SimTK::Constraint::CoordinateCoupler(impl_->matter_, new SimTK::Function::Linear(coefficients),
                                         bodies, coords);
    has_constraints_ = true;
  }
}

void SimbodyRobot::add_forces(const ForceInstaller& install_forces) {
  const Eigen::Vector3d& gravity = options_.gravity;
  const double g_norm = gravity.norm();
  if (g_norm > 0.0) {
    SimTK::Force::Gravity(impl_->forces_, impl_->matter_,
                          SimTK::UnitVec3(to_vec3(gravity / g_norm)), g_norm);
  }
  impl_->torques_ = SimTK::Force::DiscreteForces(impl_->forces_, impl_->matter_);
  impl_->joint_forces_ = new JointForcesImpl({});
  SimTK::Force::Custom(impl_->forces_, impl_->joint_forces_);
  if (install_forces) install_forces(*this, impl_->forces_);
}

void SimbodyRobot::map_indices(const std::vector<BodyGroup>& groups,
                               const std::unordered_map<std::string, int>& actuated) {
  const int n = num_joints();
  const SimTK::MobilizedBody& base = impl_->matter_.getMobilizedBody(impl_->base_body_);
  impl_->base_q_ = base.getFirstQIndex(impl_->state_);
  impl_->base_u_ = base.getFirstUIndex(impl_->state_);
  impl_->joint_body_.assign(n, SimTK::MobilizedBodyIndex());
  impl_->joint_q_.assign(n, SimTK::QIndex());
  impl_->joint_u_.assign(n, SimTK::UIndex());
  effort_limits_.resize(n);
  for (const BodyGroup& g : groups) {
    if (!g.joint) continue;
    const SimTK::MobilizedBody& mob = impl_->matter_.getMobilizedBody(g.mobod);
    if (g.joint->mimic) {
      const int master = actuated.at(g.joint->mimic->joint);
      impl_->mimic_q_.push_back(MimicCoordinate{mob.getFirstQIndex(impl_->state_), master,
                                                g.joint->mimic->multiplier,
                                                g.joint->mimic->offset});
      impl_->couplings_.push_back(
          Coupling{mob.getFirstUIndex(impl_->state_), 6 + master, g.joint->mimic->multiplier});
      continue;
    }
    const int j = actuated.at(g.joint->name);
    impl_->joint_body_[j] = g.mobod;
    impl_->joint_q_[j] = mob.getFirstQIndex(impl_->state_);
    impl_->joint_u_[j] = mob.getFirstUIndex(impl_->state_);
    impl_->couplings_.push_back(Coupling{impl_->joint_u_[j], 6 + j, 1.0});
    if (!(g.joint->effort > 0.0) || !std::isfinite(g.joint->effort)) {
      throw std::invalid_argument(describe(model_) + ": joint '" + g.joint->name +
                                  "': <limit effort> " + std::to_string(g.joint->effort) +
                                  " (an actuated joint needs a finite positive effort limit)");
    }
    effort_limits_[j] = g.joint->effort;
  }
  for (int k = 0; k < 3; ++k) {
    impl_->couplings_.push_back(Coupling{impl_->base_u_ + k, 3 + k, 1.0});  // omega
    impl_->couplings_.push_back(Coupling{impl_->base_u_ + 3 + k, k, 1.0});  // v
  }
}

void SimbodyRobot::set_passive_joint_forces(const std::vector<BodyGroup>& groups,
                                            const std::unordered_map<std::string, int>& actuated) {
  // Per-joint stability caps at the free-floating q = 0.
  impl_->system_.realize(impl_->state_, SimTK::Stage::Position);
  SimTK::Matrix Minv;
  impl_->matter_.calcMInv(impl_->state_, Minv);
  std::vector<JointPassiveParameters> passive;
  for (const BodyGroup& g : groups) {
    if (!g.joint || g.joint->mimic) continue;
    const int j = actuated.at(g.joint->name);
    passive.push_back(
        passive_parameters(*g.joint, j, Minv(impl_->joint_u_[j], impl_->joint_u_[j])));
  }
  impl_->joint_forces_->set_joints(std::move(passive));
}

JointPassiveParameters SimbodyRobot::passive_parameters(const JointInfo& ji, int j,
                                                        double inv_inertia) const {
  const SimbodyRobotOptions& o = options_;
  const std::string where = describe(model_);
  const double h = o.time_step;
  const double inertia = 1.0 / inv_inertia;
  JointPassiveParameters p;
  p.q = impl_->joint_q_[j];
  p.u = impl_->joint_u_[j];
  if (o.joint_dynamics) {
    p.damping = ji.damping;
    p.friction = ji.friction;
    if (p.damping < 0.0 || p.friction < 0.0 || !std::isfinite(p.damping) ||
        !std::isfinite(p.friction)) {
      throw std::invalid_argument(where + ": joint '" + ji.name +
                                  "': <dynamics> damping and friction must be >= 0");
    }
    if (h * p.damping * inv_inertia > 0.5) {
      std::ostringstream msg;
      msg << where << ": joint '" << ji.name << "': <dynamics damping=" << p.damping
          << "> is too high for the " << h << " s step (h*d/I = " << h * p.damping * inv_inertia
          << " with effective inertia " << inertia << "; the explicit step needs < 0.5)";
      throw std::invalid_argument(msg.str());
    }
    p.friction_velocity = std::max(o.friction_velocity, 4.0 * p.friction * h * inv_inertia);
  }
  if (o.joint_limits && ji.type != JointInfo::Type::Continuous) {
    if (!(ji.lower < ji.upper)) {
      throw std::invalid_argument(where + ": joint '" + ji.name + "': limits lower " +
                                  std::to_string(ji.lower) + " >= upper " +
                                  std::to_string(ji.upper));
    }
    p.limited = true;
    p.lower = ji.lower;
    p.upper = ji.upper;
    p.limit_stiffness = std::min(o.limit_stiffness, 0.25 * inertia / (h * h));
    p.limit_damping = 2.0 * o.limit_damping_ratio * std::sqrt(p.limit_stiffness * inertia);
  }
  return p;
}

void SimbodyRobot::size_workspaces(const std::vector<BodyGroup>& groups) {
  impl_->M_tree_.resize(impl_->nu_tree_, impl_->nu_tree_);
  impl_->J_tree_.resize(6, impl_->nu_tree_);
  impl_->residual_.resize(impl_->nu_tree_);
  impl_->udot_tree_.resize(impl_->nu_tree_);
  impl_->mobility_torques_.resize(impl_->nu_tree_);
  impl_->mobility_torques_ = 0.0;
  impl_->gravity_body_forces_.resize(impl_->matter_.getNumBodies());
  impl_->gravity_body_forces_ = SimTK::SpatialVec(SimTK::Vec3(0), SimTK::Vec3(0));
  impl_->row_tree_.resize(impl_->nu_tree_);
  for (const BodyGroup& g : groups) {
    if (g.inertia.mass <= 0.0) continue;
    impl_->mass_bodies_.push_back(g.mobod);
    impl_->mass_centers_.push_back(to_vec3(g.inertia.first_moment / g.inertia.mass));
    impl_->body_masses_.push_back(g.inertia.mass);
  }
  impl_->Jcom_tree_.resize(3 * static_cast<int>(impl_->mass_bodies_.size()), impl_->nu_tree_);
}

const std::vector<JointPassiveParameters>& SimbodyRobot::passive_joints() const {
  return impl_->joint_forces_->joints();
}

int SimbodyRobot::link_index(std::string_view link) const {
  const auto it = link_lookup_.find(std::string(link));
  if (it == link_lookup_.end()) {
    throw std::out_of_range("robot '" + model_.name + "': no link named '" + std::string(link) +
                            "'");
  }
  return it->second;
}

void SimbodyRobot::to_simbody(const FloatingBaseState& in, SimTK::State& s) const {
  const int n = num_joints();
  if (in.joint_positions.size() != n || in.joint_velocities.size() != n) {
    throw std::invalid_argument("SimbodyRobot::to_simbody: joint_positions has " +
                                std::to_string(in.joint_positions.size()) +
                                " and joint_velocities " +
                                std::to_string(in.joint_velocities.size()) +
                                " entries, the robot has " + std::to_string(n) + " joints");
  }
  SimTK::Vector& q = s.updQ();
  const Eigen::Quaterniond quat = in.base_orientation.normalized();
  q[impl_->base_q_ + 0] = quat.w();
  q[impl_->base_q_ + 1] = quat.x();
  q[impl_->base_q_ + 2] = quat.y();
  q[impl_->base_q_ + 3] = quat.z();
  for (int k = 0; k < 3; ++k) q[impl_->base_q_ + 4 + k] = in.base_position[k];
  for (int j = 0; j < n; ++j) q[impl_->joint_q_[j]] = in.joint_positions[j];
  for (const MimicCoordinate& mc : impl_->mimic_q_) {
    q[mc.q] = mc.multiplier * in.joint_positions[mc.master] + mc.offset;
  }
  SimTK::Vector& u = s.updU();
  u = 0.0;
  for (const Coupling& c : impl_->couplings_) {
    double value;
    if (c.wire < 3) {
      value = in.base_linear_velocity[c.wire];
    } else if (c.wire < 6) {
      value = in.base_angular_velocity[c.wire - 3];
    } else {
      value = in.joint_velocities[c.wire - 6];
    }
    u[c.tree_u] += c.coefficient * value;
  }
}

void SimbodyRobot::from_simbody(const SimTK::State& s, FloatingBaseState& out) const {
  const int n = num_joints();
  const SimTK::Vector& q = s.getQ();
  const SimTK::Vector& u = s.getU();
  out.base_orientation = Eigen::Quaterniond(q[impl_->base_q_], q[impl_->base_q_ + 1],
                                            q[impl_->base_q_ + 2], q[impl_->base_q_ + 3])
                             .normalized();
  for (int k = 0; k < 3; ++k) {
    out.base_position[k] = q[impl_->base_q_ + 4 + k];
    out.base_angular_velocity[k] = u[impl_->base_u_ + k];
    out.base_linear_velocity[k] = u[impl_->base_u_ + 3 + k];
  }
  if (out.joint_positions.size() != n) out.joint_positions.resize(n);
  if (out.joint_velocities.size() != n) out.joint_velocities.resize(n);
  for (int j = 0; j < n; ++j) {
    out.joint_positions[j] = q[impl_->joint_q_[j]];
    out.joint_velocities[j] = u[impl_->joint_u_[j]];
  }
}

void SimbodyRobot::normalize_base_quaternion(SimTK::State& s) const {
  SimTK::Vector& q = s.updQ();
  const double norm = std::sqrt(q[impl_->base_q_] * q[impl_->base_q_] +
                                q[impl_->base_q_ + 1] * q[impl_->base_q_ + 1] +
                                q[impl_->base_q_ + 2] * q[impl_->base_q_ + 2] +
                                q[impl_->base_q_ + 3] * q[impl_->base_q_ + 3]);
  for (int k = 0; k < 4; ++k) q[impl_->base_q_ + k] /= norm;
}

void SimbodyRobot::set_state(const FloatingBaseState& s) {
  to_simbody(s, impl_->state_);
  impl_->system_.realize(impl_->state_, SimTK::Stage::Velocity);
}

void SimbodyRobot::apply_joint_torques(SimTK::State& s,
                                       const Eigen::Ref<const Eigen::VectorXd>& tau) const {
  if (tau.size() != num_joints()) {
    throw std::invalid_argument("SimbodyRobot::apply_joint_torques: " + std::to_string(tau.size()) +
                                " torques for " + std::to_string(num_joints()) + " joints");
  }
  for (int j = 0; j < num_joints(); ++j) impl_->mobility_torques_[impl_->joint_u_[j]] = tau[j];
  impl_->torques_.setAllMobilityForces(s, impl_->mobility_torques_);
}

void SimbodyRobot::mass_matrix(Eigen::Ref<Eigen::MatrixXd> M) const {
  const int nv = num_velocities();
  if (M.rows() != nv || M.cols() != nv) {
    throw std::invalid_argument("SimbodyRobot::mass_matrix: output is " + std::to_string(M.rows()) +
                                "x" + std::to_string(M.cols()) + ", expected " +
                                std::to_string(nv) + "x" + std::to_string(nv));
  }
  impl_->matter_.calcM(impl_->state_, impl_->M_tree_);
  M.setZero();
  for (const Coupling& a : impl_->couplings_) {
    for (const Coupling& b : impl_->couplings_) {
      M(a.wire, b.wire) += a.coefficient * b.coefficient * impl_->M_tree_(a.tree_u, b.tree_u);
    }
  }
}

void SimbodyRobot::bias_forces(Eigen::Ref<Eigen::VectorXd> h) const {
  if (h.size() != num_velocities()) {
    throw std::invalid_argument("SimbodyRobot::bias_forces: output has " +
                                std::to_string(h.size()) + " entries, expected " +
                                std::to_string(num_velocities()));
  }
  impl_->udot_tree_ = 0.0;
  impl_->inverse_dynamics_tree();
  impl_->map_to_wire(impl_->residual_, h);
}

void SimbodyRobot::gravity_forces(Eigen::Ref<Eigen::VectorXd> g) const {
  if (g.size() != num_velocities()) {
    throw std::invalid_argument("SimbodyRobot::gravity_forces: output has " +
                                std::to_string(g.size()) + " entries, expected " +
                                std::to_string(num_velocities()));
  }
  impl_->update_gravity_body_forces();
  impl_->matter_.multiplyBySystemJacobianTranspose(impl_->state_, impl_->gravity_body_forces_,
                                                   impl_->residual_);
  impl_->map_to_wire(impl_->residual_, g);
  g = -g;
}

void SimbodyRobot::inverse_dynamics(const Eigen::Ref<const Eigen::VectorXd>& nudot,
                                    Eigen::Ref<Eigen::VectorXd> tau) const {
  const int nv = num_velocities();
  if (nudot.size() != nv || tau.size() != nv) {
    throw std::invalid_argument(
        "SimbodyRobot::inverse_dynamics: nudot has " + std::to_string(nudot.size()) + " and tau " +
        std::to_string(tau.size()) + " entries, expected " + std::to_string(nv));
  }
  impl_->udot_tree_ = 0.0;
  for (const Coupling& c : impl_->couplings_)
    impl_->udot_tree_[c.tree_u] += c.coefficient * nudot[c.wire];
  impl_->inverse_dynamics_tree();
  impl_->map_to_wire(impl_->residual_, tau);
}

Eigen::Isometry3d SimbodyRobot::link_pose(int link) const {
  const LinkFrame& f = impl_->link_frames_.at(link);
  return to_isometry(impl_->matter_.getMobilizedBody(f.body).getBodyTransform(impl_->state_) *
                     f.X_BL);
}

void SimbodyRobot::frame_jacobian(int link, const Eigen::Vector3d& point,
                                  Eigen::Ref<Eigen::MatrixXd> J) const {
  const int nv = num_velocities();
  if (J.rows() != 6 || J.cols() != nv) {
    throw std::invalid_argument("SimbodyRobot::frame_jacobian: output is " +
                                std::to_string(J.rows()) + "x" + std::to_string(J.cols()) +
                                ", expected 6x" + std::to_string(nv));
  }
  const LinkFrame& f = impl_->link_frames_.at(link);
  impl_->matter_.calcFrameJacobian(impl_->state_, f.body, f.X_BL * to_vec3(point), impl_->J_tree_);
  J.setZero();
  for (const Coupling& c : impl_->couplings_) {
    for (int r = 0; r < 3; ++r) {
      J(r, c.wire) += c.coefficient * impl_->J_tree_(3 + r, c.tree_u);  // linear
      J(3 + r, c.wire) += c.coefficient * impl_->J_tree_(r, c.tree_u);  // angular
    }
  }
}

void SimbodyRobot::frame_jacobian_row(
    int link, const Eigen::Vector3d& point, const Eigen::Vector3d& direction_world,
    Eigen::Ref<Eigen::RowVectorXd, 0, Eigen::InnerStride<>> row) const {
  const int nv = num_velocities();
  if (row.size() != nv) {
    throw std::invalid_argument("SimbodyRobot::frame_jacobian_row: output has " +
                                std::to_string(row.size()) + " entries, expected " +
                                std::to_string(nv));
  }
  const LinkFrame& f = impl_->link_frames_.at(link);
  const SimTK::MobilizedBody& body = impl_->matter_.getMobilizedBody(f.body);
  // Only the mobilities between the body and ground move the point: walk that path. A mobility
  // of mobilizer C whose hinge-matrix column (Simbody's H_PC_G: angular w, linear v of C's origin,
  // world) is (w, v) moves the point p by v + w × (p − o_C), so its entry is
  // dᵀv + (p − o_C) × d · w. O(path length) and allocation-free, where Simbody's transposed
  // products (multiplyByStationJacobianTranspose, multiplyBySystemJacobianTranspose) build
  // temporaries on every call.
  const SimTK::Vec3 p = body.getBodyOriginLocation(impl_->state_) +
                        body.getBodyRotation(impl_->state_) * (f.X_BL * to_vec3(point));
  const SimTK::Vec3 d = to_vec3(direction_world);
  impl_->row_tree_ = 0.0;
  for (const SimTK::MobilizedBody* c = &body; !c->isGround(); c = &c->getParentMobilizedBody()) {
    const SimTK::Vec3 r_cross_d = (p - c->getBodyOriginLocation(impl_->state_)) % d;
    const int first = c->getFirstUIndex(impl_->state_);
    const int nu = c->getNumU(impl_->state_);
    for (int k = 0; k < nu; ++k) {
      const SimTK::SpatialVec h = c->getHCol(impl_->state_, SimTK::MobilizerUIndex(k));
      impl_->row_tree_[first + k] = SimTK::dot(d, h[1]) + SimTK::dot(r_cross_d, h[0]);
    }
  }
  row.setZero();
  for (const Coupling& c : impl_->couplings_)
    row[c.wire] += c.coefficient * impl_->row_tree_[c.tree_u];
}

Eigen::Matrix<double, 6, 1> SimbodyRobot::frame_bias_acceleration(
    int link, const Eigen::Vector3d& point) const {
  const LinkFrame& f = impl_->link_frames_.at(link);
  const SimTK::SpatialVec a =
      impl_->matter_.calcBiasForFrameJacobian(impl_->state_, f.body, f.X_BL * to_vec3(point));
  Eigen::Matrix<double, 6, 1> out;
  out << to_eigen(a[1]), to_eigen(a[0]);
  return out;
}

Eigen::Matrix<double, 6, 1> SimbodyRobot::frame_velocity(int link,
                                                         const Eigen::Vector3d& point) const {
  const LinkFrame& f = impl_->link_frames_.at(link);
  const SimTK::MobilizedBody& mob = impl_->matter_.getMobilizedBody(f.body);
  const SimTK::SpatialVec& V = mob.getBodyVelocity(impl_->state_);
  const SimTK::Vec3 r = mob.getBodyRotation(impl_->state_) * (f.X_BL * to_vec3(point));
  Eigen::Matrix<double, 6, 1> out;
  out << to_eigen(V[1] + V[0] % r), to_eigen(V[0]);
  return out;
}

Eigen::Vector3d SimbodyRobot::center_of_mass() const {
  return to_eigen(impl_->matter_.calcSystemMassCenterLocationInGround(impl_->state_));
}

Eigen::Vector3d SimbodyRobot::center_of_mass_velocity() const {
  return to_eigen(impl_->matter_.calcSystemMassCenterVelocityInGround(impl_->state_));
}

void SimbodyRobot::com_jacobian(Eigen::Ref<Eigen::MatrixXd> J) const {
  const int nv = num_velocities();
  if (J.rows() != 3 || J.cols() != nv) {
    throw std::invalid_argument("SimbodyRobot::com_jacobian: output is " +
                                std::to_string(J.rows()) + "x" + std::to_string(J.cols()) +
                                ", expected 3x" + std::to_string(nv));
  }
  impl_->matter_.calcStationJacobian(impl_->state_, impl_->mass_bodies_, impl_->mass_centers_,
                                     impl_->Jcom_tree_);
  J.setZero();
  for (std::size_t k = 0; k < impl_->mass_bodies_.size(); ++k) {
    const double w = impl_->body_masses_[k] / total_mass_;
    const int row = 3 * static_cast<int>(k);
    for (const Coupling& c : impl_->couplings_) {
      for (int r = 0; r < 3; ++r)
        J(r, c.wire) += w * c.coefficient * impl_->Jcom_tree_(row + r, c.tree_u);
    }
  }
}

double SimbodyRobot::kinetic_energy() const {
  return impl_->matter_.calcKineticEnergy(impl_->state_);
}

double SimbodyRobot::potential_energy() const {
  impl_->system_.realize(impl_->state_, SimTK::Stage::Dynamics);
  return impl_->system_.calcPotentialEnergy(impl_->state_);
}

}  // namespace mindstep::dynamics
