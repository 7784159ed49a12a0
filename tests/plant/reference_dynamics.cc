#include "reference_dynamics.h"

#include <functional>
#include <map>
#include <stdexcept>

namespace mindstep::plant::test {
namespace {

using robot::JointInfo;

}  // namespace

ReferenceDynamics::ReferenceDynamics(const robot::RobotModel& model, bool lock_mimic) {
  n_ = static_cast<int>(model.actuated_joints.size());
  std::map<std::string, int> actuated;
  for (int i = 0; i < n_; ++i) actuated[model.actuated_joints[i]] = i;
  std::map<std::string, std::vector<const JointInfo*>> children;
  for (const JointInfo& j : model.joints) children[j.parent_link].push_back(&j);

  std::function<void(const std::string&, int, const JointInfo*)> add = [&](const std::string& name,
                                                                           int parent,
                                                                           const JointInfo* joint) {
    Link link;
    link.parent = parent;
    link.joint = joint;
    if (joint && joint->type != JointInfo::Type::Fixed) {
      if (joint->mimic) {
        link.actuated = actuated.at(joint->mimic->joint);
        link.multiplier = joint->mimic->multiplier;
        link.offset = joint->mimic->offset;
        link.moving = !lock_mimic;
      } else {
        link.actuated = actuated.at(joint->name);
        link.moving = true;
      }
    }
    const auto ulink = model.urdf->getLink(name);
    if (ulink->inertial) {
      const urdf::Inertial& in = *ulink->inertial;
      double x, y, z, w;
      in.origin.rotation.getQuaternion(x, y, z, w);
      const Eigen::Matrix3d R = Eigen::Quaterniond(w, x, y, z).toRotationMatrix();
      Eigen::Matrix3d I;
      I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
      link.mass = in.mass;
      link.com = Eigen::Vector3d(in.origin.position.x, in.origin.position.y, in.origin.position.z);
      link.inertia = R * I * R.transpose();
    }
    links_.push_back(link);
    names_.push_back(name);
    const int self = static_cast<int>(links_.size()) - 1;
    for (const JointInfo* j : children[name]) add(j->child_link, self, j);
  };
  add(model.root_link(), -1, nullptr);
}

double ReferenceDynamics::total_mass() const {
  double m = 0.0;
  for (const Link& l : links_) m += l.mass;
  return m;
}

ReferenceDynamics::Kinematics ReferenceDynamics::forward(
    const dynamics::FloatingBaseState& s) const {
  Kinematics k;
  k.R.resize(links_.size());
  k.o.resize(links_.size());
  for (std::size_t i = 0; i < links_.size(); ++i) {
    const Link& l = links_[i];
    if (l.parent < 0) {
      k.R[i] = s.base_orientation.normalized().toRotationMatrix();
      k.o[i] = s.base_position;
      continue;
    }
    const JointInfo& j = *l.joint;
    double q = 0.0;
    if (l.actuated >= 0)
      q = l.moving ? l.multiplier * s.joint_positions[l.actuated] + l.offset : l.offset;
    Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
    if (j.type == JointInfo::Type::Prismatic) {
      motion.translation() = j.axis * q;
    } else if (j.type != JointInfo::Type::Fixed) {
      motion.linear() = Eigen::AngleAxisd(q, j.axis).toRotationMatrix();
    }
    const Eigen::Isometry3d X = j.origin * motion;
    k.R[i] = k.R[l.parent] * X.linear();
    k.o[i] = k.o[l.parent] + k.R[l.parent] * X.translation();
  }
  return k;
}

std::vector<Eigen::Isometry3d> ReferenceDynamics::link_poses(
    const dynamics::FloatingBaseState& s) const {
  const Kinematics k = forward(s);
  std::vector<Eigen::Isometry3d> out(links_.size(), Eigen::Isometry3d::Identity());
  for (std::size_t i = 0; i < links_.size(); ++i) {
    out[i].linear() = k.R[i];
    out[i].translation() = k.o[i];
  }
  return out;
}

Eigen::Vector3d ReferenceDynamics::center_of_mass(const dynamics::FloatingBaseState& s) const {
  const Kinematics k = forward(s);
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < links_.size(); ++i) {
    c += links_[i].mass * (k.o[i] + k.R[i] * links_[i].com);
  }
  return c / total_mass();
}

Eigen::VectorXd ReferenceDynamics::inverse_dynamics(const dynamics::FloatingBaseState& s,
                                                    const Eigen::VectorXd& nudot,
                                                    const Eigen::Vector3d& gravity) const {
  const std::size_t nl = links_.size();
  const Kinematics k = forward(s);
  std::vector<Eigen::Vector3d> w(nl), v(nl), dw(nl), dv(nl), axis(nl, Eigen::Vector3d::Zero());
  std::vector<double> qd(nl, 0.0), qdd(nl, 0.0);
  for (std::size_t i = 0; i < nl; ++i) {
    const Link& l = links_[i];
    if (l.parent < 0) {
      v[i] = s.base_linear_velocity;
      w[i] = s.base_angular_velocity;
      dv[i] = nudot.head<3>();
      dw[i] = nudot.segment<3>(3);
      continue;
    }
    const int p = l.parent;
    const Eigen::Vector3d r = k.o[i] - k.o[p];
    w[i] = w[p];
    v[i] = v[p] + w[p].cross(r);
    dw[i] = dw[p];
    dv[i] = dv[p] + dw[p].cross(r) + w[p].cross(w[p].cross(r));
    if (!l.moving) continue;
    qd[i] = l.multiplier * s.joint_velocities[l.actuated];
    qdd[i] = l.multiplier * nudot[6 + l.actuated];
    axis[i] = k.R[i] * l.joint->axis;  // the axis is fixed in both the joint and the child frame
    if (l.joint->type == JointInfo::Type::Prismatic) {
      v[i] += axis[i] * qd[i];
      dv[i] += 2.0 * w[p].cross(axis[i] * qd[i]) + axis[i] * qdd[i];
    } else {
      w[i] += axis[i] * qd[i];
      dw[i] += axis[i] * qdd[i] + w[p].cross(axis[i] * qd[i]);
    }
  }
  std::vector<Eigen::Vector3d> f(nl, Eigen::Vector3d::Zero()), n(nl, Eigen::Vector3d::Zero());
  for (std::size_t i = 0; i < nl; ++i) {
    const Link& l = links_[i];
    const Eigen::Vector3d c = k.R[i] * l.com;  // origin -> com, world
    const Eigen::Vector3d ac = dv[i] + dw[i].cross(c) + w[i].cross(w[i].cross(c));
    const Eigen::Matrix3d I = k.R[i] * l.inertia * k.R[i].transpose();
    const Eigen::Vector3d F = l.mass * (ac - gravity);
    const Eigen::Vector3d N = I * dw[i] + w[i].cross(I * w[i]);
    f[i] = F;
    n[i] = N + c.cross(F);
  }
  Eigen::VectorXd tau = Eigen::VectorXd::Zero(6 + n_);
  for (std::size_t ii = nl; ii-- > 0;) {
    const Link& l = links_[ii];
    if (l.parent < 0) {
      tau.head<3>() = f[ii];
      tau.segment<3>(3) = n[ii];
      continue;
    }
    if (l.moving) {
      const double t =
          l.joint->type == JointInfo::Type::Prismatic ? axis[ii].dot(f[ii]) : axis[ii].dot(n[ii]);
      tau[6 + l.actuated] += l.multiplier * t;
    }
    const int p = l.parent;
    f[p] += f[ii];
    n[p] += n[ii] + (k.o[ii] - k.o[p]).cross(f[ii]);
  }
  return tau;
}

Eigen::MatrixXd ReferenceDynamics::mass_matrix(const dynamics::FloatingBaseState& s) const {
  dynamics::FloatingBaseState still = s;
  still.base_linear_velocity.setZero();
  still.base_angular_velocity.setZero();
  still.joint_velocities.setZero();
  const int nv = 6 + n_;
  Eigen::MatrixXd M(nv, nv);
  for (int c = 0; c < nv; ++c) {
    M.col(c) = inverse_dynamics(still, Eigen::VectorXd::Unit(nv, c), Eigen::Vector3d::Zero());
  }
  return M;
}

}  // namespace mindstep::plant::test
