#include "controller/whole_body_qp.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace mindstep::controller {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kGenerators = 16;  // 4 corners x 4 pyramid edges per contact

void require(bool ok, const char* field, double value, const char* expected) {
  if (!ok) {
    throw std::invalid_argument(std::string("WholeBodyQpConfig.") + field + " = " +
                                std::to_string(value) + ": expected " + expected);
  }
}

bool finite(const Eigen::Ref<const Eigen::MatrixXd>& m) { return m.allFinite(); }

// Rotation vector (angle · axis, world) taking `current` to `target`: R_target R_currentᵀ.
Eigen::Vector3d orientation_error(const Eigen::Matrix3d& target, const Eigen::Matrix3d& current) {
  const Eigen::AngleAxisd aa(target * current.transpose());
  return aa.angle() * aa.axis();
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

void WholeBodyQpConfig::validate() const {
  require(std::isfinite(time_step) && time_step > 0.0, "time_step", time_step, "> 0 s");
  require(max_contacts >= 0 && max_contacts <= 16, "max_contacts", max_contacts, "in [0, 16]");
  const auto non_negative = [](const char* field, double v) {
    require(std::isfinite(v) && v >= 0.0, field, v, "finite and >= 0");
  };
  non_negative("com_weight", com_weight);
  non_negative("com_kp", com_kp);
  non_negative("com_kd", com_kd);
  non_negative("moving_weight", moving_weight);
  non_negative("moving_position_kp", moving_position_kp);
  non_negative("moving_position_kd", moving_position_kd);
  non_negative("moving_orientation_kp", moving_orientation_kp);
  non_negative("moving_orientation_kd", moving_orientation_kd);
  non_negative("base_orientation_weight", base_orientation_weight);
  non_negative("base_orientation_kp", base_orientation_kp);
  non_negative("base_orientation_kd", base_orientation_kd);
  non_negative("posture_weight", posture_weight);
  non_negative("posture_kp", posture_kp);
  non_negative("posture_kd", posture_kd);
  non_negative("contact_damping", contact_damping);
  non_negative("contact_tilt_gain", contact_tilt_gain);
  // Strict positivity of the regularisation makes H positive definite whatever the tasks are.
  require(std::isfinite(acceleration_regularization) && acceleration_regularization > 0.0,
          "acceleration_regularization", acceleration_regularization, "> 0");
  require(std::isfinite(force_regularization) && force_regularization > 0.0,
          "force_regularization", force_regularization, "> 0");
  require(std::isfinite(force_scale_fraction) && force_scale_fraction > 0.0,
          "force_scale_fraction", force_scale_fraction, "> 0");
  require(std::isfinite(friction_margin) && friction_margin > 0.0 && friction_margin <= 1.0,
          "friction_margin", friction_margin, "in (0, 1]");
  require(std::isfinite(limit_safety_distance) && limit_safety_distance >= 0.0,
          "limit_safety_distance", limit_safety_distance, ">= 0");
  require(std::isfinite(limit_influence_distance) &&
              limit_influence_distance > limit_safety_distance,
          "limit_influence_distance", limit_influence_distance, "> limit_safety_distance");
  require(std::isfinite(limit_damper_gain) && limit_damper_gain > 0.0, "limit_damper_gain",
          limit_damper_gain, "> 0");
  require(std::isfinite(limit_max_acceleration) && limit_max_acceleration > 0.0,
          "limit_max_acceleration", limit_max_acceleration, "> 0");
  require(std::isfinite(torque_limit_fraction) && torque_limit_fraction > 0.0 &&
              torque_limit_fraction <= 1.0,
          "torque_limit_fraction", torque_limit_fraction, "in (0, 1]");
}

const char* to_string(WbcStatus status) {
  switch (status) {
    case WbcStatus::kOk: return "ok";
    case WbcStatus::kInvalidState: return "invalid_state";
    case WbcStatus::kInvalidTarget: return "invalid_target";
    case WbcStatus::kQpFailed: return "qp_failed";
  }
  return "unknown";
}

WholeBodyQp::WholeBodyQp(const robot::RobotModel& robot, const robot::Scene& scene,
                         const WholeBodyQpConfig& config,
                         const dynamics::SimbodyRobotOptions& model_options)
    : config_(config), scene_(scene) {
  config_.validate();
  config_.self_collision.validate();
  qp::validate(qp::QpDimensions{1, 0, 0}, config_.qp);
  robot_ = std::make_unique<dynamics::SimbodyRobot>(robot, model_options);
  n_ = robot_->num_joints();
  nv_ = robot_->num_velocities();
  mass_ = robot_->total_mass();
  gravity_ = model_options.gravity;
  // The force unit is a share of the weight; without gravity, of the weight under 1 g.
  const double g_norm = gravity_.norm() > 1e-6 ? gravity_.norm() : 9.81;
  force_scale_ = config_.force_scale_fraction * mass_ * g_norm;

  for (const robot::ContactSurface& s : robot.surfaces) {
    SurfaceInfo info;
    info.link = robot_->link_index(s.frame);
    info.origin_in_link = s.pose.translation();
    info.rotation_in_link = s.pose.linear();
    info.corners_in_link = s.corners_in_frame();
    surfaces_.push_back(info);
  }
  for (const robot::ContactSurface& s : scene_.surfaces) {
    scene_normal_.push_back(scene_.surface_in_world(s.name).linear().col(2));
    scene_friction_.push_back(s.friction);
  }

  q_lower_.resize(n_);
  q_upper_.resize(n_);
  for (int j = 0; j < n_; ++j) {
    const robot::JointInfo& joint = robot.joint(robot.actuated_joints[static_cast<std::size_t>(j)]);
    const bool bounded = joint.type != robot::JointInfo::Type::Continuous;
    q_lower_[j] = bounded ? joint.lower : -kInf;
    q_upper_[j] = bounded ? joint.upper : kInf;
  }
  tau_max_ = config_.torque_limit_fraction * robot_->effort_limits();

  if (config_.self_collision_avoidance) {
    dampers_ = std::make_unique<SelfCollisionDampers>(robot, *robot_, config_.self_collision);
    max_damper_rows_ = dampers_->num_shape_pairs();
  }
  if (config_.scene_collision_avoidance) {
    scene_dampers_ =
        std::make_unique<SceneCollisionDampers>(robot, *robot_, scene_, config_.scene_collision);
    scene_exclusions_ = scene_dampers_->make_exclusions();
    max_damper_rows_ += scene_dampers_->num_shape_pairs();
  }
  for (int k = 0; k <= config_.max_contacts; ++k) {
    qp::QpDimensions dims;
    dims.num_variables = nv_ + kGenerators * k;
    dims.max_equalities = 6 + 6 * k;
    dims.max_inequalities = n_ + max_damper_rows_;
    solvers_.push_back(std::make_unique<qp::DenseQpSolver>(dims, config_.qp));
  }

  const int nc = config_.max_contacts;
  const int nx = nv_ + kGenerators * nc;
  M_ = Eigen::MatrixXd::Zero(nv_, nv_);
  h_ = Eigen::VectorXd::Zero(nv_);
  nu_ = Eigen::VectorXd::Zero(nv_);
  J_ = Eigen::MatrixXd::Zero(6, nv_);
  Gamma_ = Eigen::MatrixXd::Zero(6, kGenerators);
  JtG_ = Eigen::MatrixXd::Zero(nv_, kGenerators * nc);
  generators_.assign(static_cast<std::size_t>(nc), {});
  H_ = Eigen::MatrixXd::Zero(nx, nx);
  g_ = Eigen::VectorXd::Zero(nx);
  A_eq_ = Eigen::MatrixXd::Zero(6 + 6 * nc, nx);
  b_eq_ = Eigen::VectorXd::Zero(6 + 6 * nc);
  C_ = Eigen::MatrixXd::Zero(n_ + max_damper_rows_, nx);
  c_lower_ = Eigen::VectorXd::Zero(n_ + max_damper_rows_);
  c_upper_ = Eigen::VectorXd::Zero(n_ + max_damper_rows_);
  x_lower_ = Eigen::VectorXd::Zero(nx);
  x_upper_ = Eigen::VectorXd::Zero(nx);
  A_com_ = Eigen::MatrixXd::Zero(3, kGenerators * nc);
  b_task_ = Eigen::VectorXd::Zero(6);
  last_torque_ = Eigen::VectorXd::Zero(n_);
}

WholeBodyQp::~WholeBodyQp() = default;

WholeBodyQpOutput WholeBodyQp::make_output() const {
  WholeBodyQpOutput out;
  out.torque = Eigen::VectorXd::Zero(n_);
  out.acceleration = Eigen::VectorXd::Zero(nv_);
  out.contacts.assign(static_cast<std::size_t>(config_.max_contacts), ContactForces{});
  for (ContactForces& c : out.contacts) {
    c.corner_position.fill(Eigen::Vector3d::Zero());
    c.corner_force.fill(Eigen::Vector3d::Zero());
  }
  return out;
}

bool WholeBodyQp::state_valid(const dynamics::FloatingBaseState& s) const {
  if (s.joint_positions.size() != n_ || s.joint_velocities.size() != n_) return false;
  if (!s.base_position.allFinite() || !s.base_orientation.coeffs().allFinite() ||
      !s.base_linear_velocity.allFinite() || !s.base_angular_velocity.allFinite() ||
      !s.joint_positions.allFinite() || !s.joint_velocities.allFinite()) {
    return false;
  }
  return s.base_orientation.norm() > 0.5;  // normalisable, not a zero quaternion
}

bool WholeBodyQp::targets_valid(const FsmOutput& t) const {
  const int n_robot = static_cast<int>(surfaces_.size());
  const int n_scene = static_cast<int>(scene_normal_.size());
  if (static_cast<int>(t.active_contacts.size()) > config_.max_contacts) return false;
  for (const ActiveContact& c : t.active_contacts) {
    if (c.robot_surface < 0 || c.robot_surface >= n_robot) return false;
    if (c.scene_surface < 0 || c.scene_surface >= n_scene) return false;
  }
  if (!std::isfinite(t.release_load_fraction)) return false;
  if (!t.com_target.allFinite() || !t.com_velocity.allFinite() ||
      !finite(t.posture_base_target.matrix())) {
    return false;
  }
  if (t.posture_joint_target.size() != n_ || !t.posture_joint_target.allFinite()) return false;
  if (t.moving_surface >= n_robot || t.moving_surface < -1) return false;
  if (t.moving_scene_surface >= n_scene || t.moving_scene_surface < -1) return false;
  if (t.moving_surface >= 0 && (!t.moving_target_position.allFinite() ||
                                !t.moving_target_velocity.allFinite() ||
                                !t.moving_target_orientation.coeffs().allFinite() ||
                                t.moving_target_orientation.norm() < 0.5)) {
    return false;
  }
  return true;
}

void WholeBodyQp::hold(WbcStatus status, WholeBodyQpOutput& out) const {
  out.status = status;
  out.holding = true;
  out.torque = last_torque_;
}

void WholeBodyQp::update(const dynamics::FloatingBaseState& state, const FsmOutput& targets,
                         WholeBodyQpOutput& out) {
  const auto t0 = std::chrono::steady_clock::now();
  out.iterations = 0;
  out.solve_time = 0.0;
  if (!state_valid(state)) {
    hold(WbcStatus::kInvalidState, out);
    out.tick_time = seconds_since(t0);
    return;
  }
  if (!targets_valid(targets)) {
    hold(WbcStatus::kInvalidTarget, out);
    out.tick_time = seconds_since(t0);
    return;
  }
  try {
    robot_->set_state(state);
  } catch (const std::exception&) {
    hold(WbcStatus::kInvalidState, out);
    out.tick_time = seconds_since(t0);
    return;
  }

  const int n = n_;
  const int nv = nv_;
  const int nc = static_cast<int>(targets.active_contacts.size());
  const int nw = kGenerators * nc;
  const int nx = nv + nw;
  const int m_eq = 6 + 6 * nc;
  const double s = force_scale_;
  out.moving_position_error = 0.0;
  out.moving_orientation_error = 0.0;

  robot_->mass_matrix(M_);
  robot_->bias_forces(h_);
  state.generalized_velocity(nu_);

  auto H = H_.topLeftCorner(nx, nx);
  auto g = g_.head(nx);
  auto A_eq = A_eq_.topLeftCorner(m_eq, nx);
  auto b_eq = b_eq_.head(m_eq);
  auto C = C_.topLeftCorner(n, nx);
  H.setZero();
  g.setZero();
  A_eq.setZero();

  // ---- contacts: Jacobians, generators, non-sliding equalities ----
  for (int c = 0; c < nc; ++c) {
    const ActiveContact& active = targets.active_contacts[static_cast<std::size_t>(c)];
    const SurfaceInfo& si = surfaces_[static_cast<std::size_t>(active.robot_surface)];
    const Eigen::Isometry3d link_pose = robot_->link_pose(si.link);
    const Eigen::Vector3d origin = link_pose * si.origin_in_link;
    robot_->frame_jacobian(si.link, si.origin_in_link, J_);
    const Eigen::Matrix<double, 6, 1> bias = robot_->frame_bias_acceleration(si.link, si.origin_in_link);

    const Eigen::Vector3d normal = scene_normal_[static_cast<std::size_t>(active.scene_surface)];
    const double mu =
        config_.friction_margin * scene_friction_[static_cast<std::size_t>(active.scene_surface)];
    const Eigen::Vector3d t1 = normal.unitOrthogonal();
    const Eigen::Vector3d t2 = normal.cross(t1);
    std::array<Eigen::Vector3d, 4>& gen = generators_[static_cast<std::size_t>(c)];
    gen[0] = (normal + mu * t1).normalized();
    gen[1] = (normal - mu * t1).normalized();
    gen[2] = (normal + mu * t2).normalized();
    gen[3] = (normal - mu * t2).normalized();

    ContactForces& cf = out.contacts[static_cast<std::size_t>(c)];
    cf.robot_surface = active.robot_surface;
    cf.normal = normal;
    cf.friction = mu;
    for (int k = 0; k < 4; ++k) {
      const Eigen::Vector3d corner = link_pose * si.corners_in_link[static_cast<std::size_t>(k)];
      cf.corner_position[static_cast<std::size_t>(k)] = corner;
      const Eigen::Vector3d r = corner - origin;
      for (int i = 0; i < 4; ++i) {
        const Eigen::Vector3d& gi = gen[static_cast<std::size_t>(i)];
        Gamma_.col(4 * k + i).head<3>() = gi;
        Gamma_.col(4 * k + i).tail<3>() = r.cross(gi);
      }
    }
    JtG_.middleCols(kGenerators * c, kGenerators).noalias() = s * J_.transpose() * Gamma_;
    // CoM task rows: total contact force / m (per unit w).
    A_com_.middleCols(kGenerators * c, kGenerators) = (s / mass_) * Gamma_.topRows<3>();

    // Non-sliding: J nudot = -Jdot nu - damping J nu.
    A_eq.block(6 + 6 * c, 0, 6, nv) = J_;
    Eigen::Matrix<double, 6, 1> velocity;
    velocity.noalias() = J_ * nu_;  // into fixed storage: a nested product would allocate
    b_eq.segment<6>(6 + 6 * c) = -bias - config_.contact_damping * velocity;
    // Tilt alignment: a link set down slightly tilted touches with one edge, and holding it there
    // (zero acceleration) would keep the QP distributing force over corners that do not touch.
    // The rotational rows therefore also turn the surface normal onto the opposite of the scene
    // normal (rotation about the touching edge is what the physical contact allows); flat on the
    // surface the term vanishes.
    const Eigen::Vector3d robot_normal = link_pose.linear() * si.rotation_in_link.col(2);
    b_eq.segment<3>(6 + 6 * c + 3) += config_.contact_tilt_gain * robot_normal.cross(-normal);
  }

  // ---- base rows of the equations of motion: M_b nudot - (JᵀΓ s)_b w = -h_b ----
  A_eq.topLeftCorner(6, nv) = M_.topRows(6);
  A_eq.block(0, nv, 6, nw) = -JtG_.topLeftCorner(6, nw);
  b_eq.head<6>() = -h_.head<6>();

  // ---- torque limits ----
  C.leftCols(nv) = M_.bottomRows(n);
  C.rightCols(nw) = -JtG_.bottomLeftCorner(n, nw);
  c_lower_.head(n) = -tau_max_ - h_.tail(n);
  c_upper_.head(n) = tau_max_ - h_.tail(n);

  // ---- self-collision dampers: rows on nudot only ----
  int m_in = n;
  if (dampers_) {
    const int rows =
        dampers_->assemble(*robot_, nu_, config_.time_step, C_.block(n, 0, max_damper_rows_, nv),
                           c_lower_.segment(n, max_damper_rows_));
    C_.block(n, nv, rows, nw).setZero();
    c_upper_.segment(n, rows).setConstant(kInf);
    m_in = n + rows;
    out.min_self_distance = dampers_->min_distance();
  }
  // ---- scene-collision dampers: every link against every box, except the links standing on a
  // body through an active contact, and the moving link coming down onto its goal surface ----
  out.scene_closest_link = out.scene_closest_body = nullptr;
  if (scene_dampers_) {
    scene_exclusions_.clear();
    for (const ActiveContact& c : targets.active_contacts) {
      scene_dampers_->exclude_contact(scene_exclusions_, c.robot_surface, c.scene_surface);
    }
    if (targets.moving_surface >= 0 && targets.moving_scene_surface >= 0) {
      scene_dampers_->allow_landing(scene_exclusions_, targets.moving_surface,
                                    targets.moving_scene_surface);
    }
    const int free_rows = static_cast<int>(C_.rows()) - m_in;
    const int rows = scene_dampers_->assemble(*robot_, nu_, config_.time_step, scene_exclusions_,
                                              C_.block(m_in, 0, free_rows, nv),
                                              c_lower_.segment(m_in, free_rows));
    C_.block(m_in, nv, rows, nw).setZero();
    c_upper_.segment(m_in, rows).setConstant(kInf);
    m_in += rows;
    const SceneCollisionDampers::ClosestPair& closest = scene_dampers_->closest_pair();
    out.min_scene_distance = closest.distance;
    out.scene_closest_link = closest.link;
    out.scene_closest_body = closest.body;
  }

  // ---- simple bounds: free base, joint-limit dampers, w >= 0 ----
  auto x_lower = x_lower_.head(nx);
  auto x_upper = x_upper_.head(nx);
  x_lower.head<6>().setConstant(-kInf);
  x_upper.head<6>().setConstant(kInf);
  const double dt = config_.time_step;
  const double di = config_.limit_influence_distance;
  const double ds = config_.limit_safety_distance;
  const double xi = config_.limit_damper_gain;
  const double amax = config_.limit_max_acceleration;
  for (int j = 0; j < n; ++j) {
    const double q = state.joint_positions[j];
    const double qd = state.joint_velocities[j];
    double lo = -kInf;
    double hi = kInf;
    const double d_low = q - q_lower_[j];
    if (d_low < di) lo = std::clamp((-xi * (d_low - ds) / (di - ds) - qd) / dt, -amax, amax);
    const double d_up = q_upper_[j] - q;
    if (d_up < di) hi = std::clamp((xi * (d_up - ds) / (di - ds) - qd) / dt, -amax, amax);
    if (lo > hi) lo = hi = 0.5 * (lo + hi);  // joint range narrower than 2 d_s
    x_lower[6 + j] = lo;
    x_upper[6 + j] = hi;
  }
  x_lower.tail(nw).setZero();
  x_upper.tail(nw).setConstant(kInf);
  // A contact being removed ("Shift CoM") is unloaded through its weights: each of its 16
  // generator weights is capped at 1/16 of the allowed normal force, so the contact's total
  // normal force stays below release_load_fraction · m g (every generator has the same normal
  // component 1/sqrt(1 + μ'²)). As bounds on w this costs the solver nothing.
  for (int c = 0; c < nc; ++c) {
    if (targets.active_contacts[static_cast<std::size_t>(c)].robot_surface !=
        targets.releasing_surface) {
      continue;
    }
    const double mu = out.contacts[static_cast<std::size_t>(c)].friction;
    const double normal_per_unit_w = s / std::sqrt(1.0 + mu * mu);
    const double cap = std::max(0.0, targets.release_load_fraction) * mass_ * gravity_.norm() /
                       (kGenerators * normal_per_unit_w);
    x_upper.segment(nv + kGenerators * c, kGenerators).setConstant(cap);
  }

  // ---- objective ----
  H.diagonal().head(nv).setConstant(config_.acceleration_regularization);
  H.diagonal().tail(nw).setConstant(config_.force_regularization);

  // Posture: qdd_j -> kp (q*_j - q_j) - kd qd_j.
  {
    const double w = config_.posture_weight;
    H.diagonal().segment(6, n).array() += w;
    g.segment(6, n) -= w * (config_.posture_kp *
                                (targets.posture_joint_target - state.joint_positions) -
                            config_.posture_kd * state.joint_velocities);
  }
  // Base orientation: omegadot -> kp err - kd omega (world frame).
  {
    const double w = config_.base_orientation_weight;
    const Eigen::Vector3d err =
        orientation_error(targets.posture_base_target.linear(),
                          state.base_orientation.normalized().toRotationMatrix());
    out.base_orientation_error = err.norm();
    H.diagonal().segment<3>(3).array() += w;
    g.segment<3>(3) -= w * (config_.base_orientation_kp * err -
                            config_.base_orientation_kd * state.base_angular_velocity);
  }
  // CoM on the forces: (Σ f)/m + gravity -> kp (c* - c) - kd cdot.
  {
    const double w = config_.com_weight;
    // The base translation rows of M nu are the total linear momentum m cdot (see the file
    // comment of the header), which spares the CoM Jacobian (one station Jacobian per body).
    const Eigen::Vector3d com = robot_->center_of_mass();
    const Eigen::Vector3d com_velocity = (M_.topRows<3>() * nu_) / mass_;
    out.com_error = (targets.com_target - com).norm();
    const Eigen::Vector3d b = config_.com_kp * (targets.com_target - com) +
                              config_.com_kd * (targets.com_velocity - com_velocity) - gravity_;
    if (nw > 0) {
      const auto A = A_com_.leftCols(nw);
      H.bottomRightCorner(nw, nw).noalias() += w * A.transpose() * A;
      g.tail(nw).noalias() -= w * A.transpose() * b;
    }
  }
  // Moving link: 6-D surface-frame acceleration -> PD on position and orientation.
  if (targets.moving_surface >= 0) {
    const SurfaceInfo& si = surfaces_[static_cast<std::size_t>(targets.moving_surface)];
    const Eigen::Isometry3d link_pose = robot_->link_pose(si.link);
    const Eigen::Vector3d origin = link_pose * si.origin_in_link;
    const Eigen::Matrix3d rotation = link_pose.linear() * si.rotation_in_link;
    robot_->frame_jacobian(si.link, si.origin_in_link, J_);
    const Eigen::Matrix<double, 6, 1> bias = robot_->frame_bias_acceleration(si.link, si.origin_in_link);
    Eigen::Matrix<double, 6, 1> velocity;
    velocity.noalias() = J_ * nu_;
    const Eigen::Matrix3d target_rotation =
        targets.moving_target_orientation.normalized().toRotationMatrix();
    const Eigen::Vector3d position_error = targets.moving_target_position - origin;
    const Eigen::Vector3d rotation_error = orientation_error(target_rotation, rotation);
    out.moving_position_error = position_error.norm();
    out.moving_orientation_error = rotation_error.norm();
    b_task_.head<3>() = config_.moving_position_kp * position_error +
                        config_.moving_position_kd *
                            (targets.moving_target_velocity - velocity.head<3>()) -
                        bias.head<3>();
    b_task_.tail<3>() = config_.moving_orientation_kp * rotation_error -
                        config_.moving_orientation_kd * velocity.tail<3>() - bias.tail<3>();
    const double w = config_.moving_weight;
    H.topLeftCorner(nv, nv).noalias() += w * J_.transpose() * J_;
    g.head(nv).noalias() -= w * J_.transpose() * b_task_;
  }

  // ---- solve ----
  qp::DenseQpSolver& solver = *solvers_[static_cast<std::size_t>(nc)];
  const qp::QpProblem problem{H,
                              g,
                              A_eq,
                              b_eq,
                              C_.topLeftCorner(m_in, nx),
                              c_lower_.head(m_in),
                              c_upper_.head(m_in),
                              x_lower,
                              x_upper};
  const auto t_solve = std::chrono::steady_clock::now();
  const qp::QpResult* solved = &solver.solve(problem);
  out.dampers_relaxed = false;
  if (!solved->optimal() && m_in > n) {
    // The damper rows can contradict the torque limits (a link already inside its safety
    // distance asks for more separating acceleration than the motors give). Holding a stale
    // torque through a dynamic phase drops the robot, so the tick is solved again with the torque
    // limits only: collision avoidance is lost for one tick instead of control.
    const int iterations = solved->iterations();
    const qp::QpProblem relaxed{H,          g,           A_eq,       b_eq,   C_.topLeftCorner(n, nx),
                                c_lower_.head(n), c_upper_.head(n), x_lower, x_upper};
    solved = &solver.solve(relaxed);
    out.iterations_relaxed_first = iterations;
    out.dampers_relaxed = true;
  }
  if (!solved->optimal() && m_in > 0) {
    // Still infeasible: the torque limits themselves cannot be met with the contacts held (a
    // stretched leg under load). The plant saturates torques anyway; a saturated but consistent
    // command keeps the robot under control where a held stale one does not.
    const qp::QpProblem unconstrained{H,       g,       A_eq,     b_eq,   C_.topLeftCorner(0, nx),
                                      c_lower_.head(0), c_upper_.head(0), x_lower, x_upper};
    solved = &solver.solve(unconstrained);
    out.dampers_relaxed = true;
    out.torque_limits_relaxed = true;
  } else {
    out.torque_limits_relaxed = false;
  }
  const qp::QpResult& result = *solved;
  out.solve_time = seconds_since(t_solve);
  out.qp_status = result.status();
  out.iterations = result.iterations();
  out.objective = result.objective();
  out.num_variables = nx;
  out.num_equalities = m_eq;
  out.num_inequalities = m_in;
  if (!result.optimal() || !result.x().allFinite()) {
    hold(WbcStatus::kQpFailed, out);
    out.tick_time = seconds_since(t0);
    return;
  }

  // ---- torques from the joint rows: tau = M_j nudot + h_j - (JᵀΓ s)_j w ----
  const auto nudot = result.x().head(nv);
  const auto w = result.x().tail(nw);
  out.torque.noalias() = M_.bottomRows(n) * nudot;
  out.torque += h_.tail(n);
  out.torque.noalias() -= JtG_.bottomLeftCorner(n, nw) * w;
  out.acceleration = nudot;
  out.num_contacts = nc;
  for (int c = 0; c < nc; ++c) {
    ContactForces& cf = out.contacts[static_cast<std::size_t>(c)];
    const std::array<Eigen::Vector3d, 4>& gen = generators_[static_cast<std::size_t>(c)];
    const Eigen::Vector3d center = 0.25 * (cf.corner_position[0] + cf.corner_position[1] +
                                           cf.corner_position[2] + cf.corner_position[3]);
    cf.force.setZero();
    cf.moment.setZero();
    for (int k = 0; k < 4; ++k) {
      Eigen::Vector3d f = Eigen::Vector3d::Zero();
      for (int i = 0; i < 4; ++i) f += s * w[kGenerators * c + 4 * k + i] * gen[static_cast<std::size_t>(i)];
      cf.corner_force[static_cast<std::size_t>(k)] = f;
      cf.force += f;
      cf.moment += (cf.corner_position[static_cast<std::size_t>(k)] - center).cross(f);
    }
  }
  out.status = WbcStatus::kOk;
  out.holding = false;
  last_torque_ = out.torque;
  out.tick_time = seconds_since(t0);
}

}  // namespace mindstep::controller
