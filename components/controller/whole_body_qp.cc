#include "controller/whole_body_qp.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "controller/config_check.h"

namespace mindstep::controller {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

bool finite(const Eigen::Ref<const Eigen::MatrixXd>& m) { return m.allFinite(); }

// The config after every check the constructor makes before it builds anything.
const WholeBodyQpConfig& validated(const WholeBodyQpConfig& config) {
  config.validate();
  config.self_collision.validate();
  qp::validate(qp::QpDimensions{1, 0, 0}, config.qp);
  return config;
}

// The force unit is a share of the weight; without gravity, of the weight under 1 g.
double force_scale(const WholeBodyQpConfig& config, double mass, const Eigen::Vector3d& gravity) {
  const double g_norm = gravity.norm() > 1e-6 ? gravity.norm() : 9.81;
  return config.force_scale_fraction * mass * g_norm;
}

// Joint position limits, actuated order (lower or upper; ±inf for a continuous joint).
Eigen::VectorXd position_limits(const robot::RobotModel& robot, int n, bool upper) {
  Eigen::VectorXd limits(n);
  for (int j = 0; j < n; ++j) {
    const robot::JointInfo& joint = robot.joint(robot.actuated_joints[static_cast<std::size_t>(j)]);
    const bool bounded = joint.type != robot::JointInfo::Type::Continuous;
    limits[j] = bounded ? (upper ? joint.upper : joint.lower) : (upper ? kInf : -kInf);
  }
  return limits;
}

ContactConstraintParameters contact_parameters(const WholeBodyQpConfig& config,
                                               double force_scale) {
  ContactConstraintParameters p;
  p.force_scale = force_scale;
  p.friction_margin = config.friction_margin;
  p.contact_damping = config.contact_damping;
  p.contact_tilt_gain = config.contact_tilt_gain;
  return p;
}

JointLimitDamperParameters limit_parameters(const WholeBodyQpConfig& config) {
  JointLimitDamperParameters p;
  p.time_step = config.time_step;
  p.influence_distance = config.limit_influence_distance;
  p.safety_distance = config.limit_safety_distance;
  p.gain = config.limit_damper_gain;
  p.max_acceleration = config.limit_max_acceleration;
  return p;
}

MovingLinkGains moving_gains(const WholeBodyQpConfig& config) {
  MovingLinkGains gains;
  gains.weight = config.moving_weight;
  gains.position_kp = config.moving_position_kp;
  gains.position_kd = config.moving_position_kd;
  gains.orientation_kp = config.moving_orientation_kp;
  gains.orientation_kd = config.moving_orientation_kd;
  return gains;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

void WholeBodyQpConfig::validate() const {
  require_field("WholeBodyQpConfig", std::isfinite(time_step) && time_step > 0.0, "time_step",
                time_step, "> 0 s");
  require_field("WholeBodyQpConfig", max_contacts >= 0 && max_contacts <= 16, "max_contacts",
                max_contacts, "in [0, 16]");
  const auto non_negative = [](const char* field, double v) {
    require_field("WholeBodyQpConfig", std::isfinite(v) && v >= 0.0, field, v, "finite and >= 0");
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
  require_field("WholeBodyQpConfig",
                std::isfinite(acceleration_regularization) && acceleration_regularization > 0.0,
                "acceleration_regularization", acceleration_regularization, "> 0");
  require_field("WholeBodyQpConfig",
                std::isfinite(force_regularization) && force_regularization > 0.0,
                "force_regularization", force_regularization, "> 0");
  require_field("WholeBodyQpConfig",
                std::isfinite(force_scale_fraction) && force_scale_fraction > 0.0,
                "force_scale_fraction", force_scale_fraction, "> 0");
  require_field("WholeBodyQpConfig",
                std::isfinite(friction_margin) && friction_margin > 0.0 && friction_margin <= 1.0,
                "friction_margin", friction_margin, "in (0, 1]");
  require_field("WholeBodyQpConfig",
                std::isfinite(limit_safety_distance) && limit_safety_distance >= 0.0,
                "limit_safety_distance", limit_safety_distance, ">= 0");
  require_field(
      "WholeBodyQpConfig",
      std::isfinite(limit_influence_distance) && limit_influence_distance > limit_safety_distance,
      "limit_influence_distance", limit_influence_distance, "> limit_safety_distance");
  require_field("WholeBodyQpConfig", std::isfinite(limit_damper_gain) && limit_damper_gain > 0.0,
                "limit_damper_gain", limit_damper_gain, "> 0");
  require_field("WholeBodyQpConfig",
                std::isfinite(limit_max_acceleration) && limit_max_acceleration > 0.0,
                "limit_max_acceleration", limit_max_acceleration, "> 0");
  require_field("WholeBodyQpConfig",
                std::isfinite(torque_limit_fraction) && torque_limit_fraction > 0.0 &&
                    torque_limit_fraction <= 1.0,
                "torque_limit_fraction", torque_limit_fraction, "in (0, 1]");
}

const char* to_string(WbcStatus status) {
  switch (status) {
    case WbcStatus::kOk:
      return "ok";
    case WbcStatus::kInvalidState:
      return "invalid_state";
    case WbcStatus::kInvalidTarget:
      return "invalid_target";
    case WbcStatus::kQpFailed:
      return "qp_failed";
  }
  return "unknown";
}

WholeBodyQp::WholeBodyQp(const robot::RobotModel& robot, const robot::Scene& scene,
                         const WholeBodyQpConfig& config,
                         const dynamics::SimbodyRobotOptions& model_options)
    : config_(validated(config)),
      scene_(scene),
      robot_(std::make_unique<dynamics::SimbodyRobot>(robot, model_options)),
      n_(robot_->num_joints()),
      nv_(robot_->num_velocities()),
      mass_(robot_->total_mass()),
      gravity_(model_options.gravity),
      force_scale_(force_scale(config_, mass_, gravity_)),
      num_robot_surfaces_(static_cast<int>(robot.surfaces.size())),
      num_scene_surfaces_(static_cast<int>(scene_.surfaces.size())),
      dynamics_(nv_),
      contacts_(surface_frames(robot, *robot_), scene_normals(scene_), scene_frictions(scene_),
                contact_parameters(config_, force_scale_), nv_, config_.max_contacts),
      torque_limits_(config_.torque_limit_fraction * robot_->effort_limits()),
      collisions_(robot, *robot_, scene_, config_.self_collision_avoidance, config_.self_collision,
                  config_.scene_collision_avoidance, config_.scene_collision, config_.time_step),
      joint_limits_(position_limits(robot, n_, false), position_limits(robot, n_, true),
                    limit_parameters(config_)),
      force_bounds_(force_scale_, mass_, gravity_.norm()),
      regularization_(config_.acceleration_regularization, config_.force_regularization),
      posture_(config_.posture_weight, config_.posture_kp, config_.posture_kd),
      base_orientation_(config_.base_orientation_weight, config_.base_orientation_kp,
                        config_.base_orientation_kd),
      com_(config_.com_weight, config_.com_kp, config_.com_kd, mass_, gravity_,
           config_.max_contacts),
      moving_link_(surface_frames(robot, *robot_), moving_gains(config_), nv_),
      qp_(nv_ + kContactGenerators * config_.max_contacts, 6 + 6 * config_.max_contacts,
          n_ + collisions_.max_rows()),
      last_torque_(Eigen::VectorXd::Zero(n_)) {
  for (int k = 0; k <= config_.max_contacts; ++k) {
    qp::QpDimensions dims;
    dims.num_variables = nv_ + kContactGenerators * k;
    dims.max_equalities = 6 + 6 * k;
    dims.max_inequalities = n_ + collisions_.max_rows();
    solvers_.push_back(std::make_unique<qp::DenseQpSolver>(dims, config_.qp));
  }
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
  const int n_robot = num_robot_surfaces_;
  const int n_scene = num_scene_surfaces_;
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
  if (t.moving_surface >= 0 &&
      (!t.moving_target_position.allFinite() || !t.moving_target_velocity.allFinite() ||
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

  QpLayout layout;
  layout.n = n_;
  layout.nv = nv_;
  layout.nc = static_cast<int>(targets.active_contacts.size());
  out.moving_position_error = 0.0;
  out.moving_orientation_error = 0.0;
  dynamics_.update(*robot_, state);
  qp_.reset(layout);
  const int m_in = assemble_constraints(layout, targets, out);
  assemble_objective(layout, targets, out);

  const qp::QpResult& result = solve(layout, m_in, out);
  if (!result.optimal() || !result.x().allFinite()) {
    hold(WbcStatus::kQpFailed, out);
    out.tick_time = seconds_since(t0);
    return;
  }
  EquationsOfMotion::joint_torques(layout, dynamics_, contacts_.generalized_forces(), result.x(),
                                   out.torque);
  out.acceleration = result.x().head(layout.nv);
  out.num_contacts = layout.nc;
  contacts_.report_forces(layout, result.x().tail(layout.nw()), out.contacts);
  out.status = WbcStatus::kOk;
  out.holding = false;
  last_torque_ = out.torque;
  out.tick_time = seconds_since(t0);
}

int WholeBodyQp::assemble_constraints(const QpLayout& layout, const FsmOutput& targets,
                                      WholeBodyQpOutput& out) {
  contacts_.assemble(layout, dynamics_, targets.active_contacts, qp_, out.contacts);
  EquationsOfMotion::assemble_base_rows(layout, dynamics_, contacts_.generalized_forces(), qp_);
  torque_limits_.assemble(layout, dynamics_, contacts_.generalized_forces(), qp_);
  const int m_in = collisions_.assemble(layout, dynamics_, targets, layout.n, qp_, out);
  joint_limits_.assemble_bounds(layout, *dynamics_.state, qp_);
  force_bounds_.assemble_bounds(layout, targets, contacts_, qp_);
  return m_in;
}

void WholeBodyQp::assemble_objective(const QpLayout& layout, const FsmOutput& targets,
                                     WholeBodyQpOutput& out) {
  const dynamics::FloatingBaseState& state = *dynamics_.state;
  regularization_.set(layout, qp_);
  posture_.add(layout, state, targets.posture_joint_target, qp_);
  out.base_orientation_error =
      base_orientation_.add(layout, state, targets.posture_base_target.linear(), qp_);
  out.com_error = com_.add(layout, dynamics_, contacts_.wrench_map(), force_scale_,
                           targets.com_target, targets.com_velocity, qp_);
  if (targets.moving_surface >= 0) {
    const MovingLinkTask::Errors errors =
        moving_link_.add(layout, dynamics_, targets.moving_surface, targets.moving_target_position,
                         targets.moving_target_velocity, targets.moving_target_orientation, qp_);
    out.moving_position_error = errors.position;
    out.moving_orientation_error = errors.orientation;
  }
}

const qp::QpResult& WholeBodyQp::solve(const QpLayout& layout, int m_in, WholeBodyQpOutput& out) {
  const int n = layout.n;
  const int nx = layout.nx();
  const int m_eq = layout.num_equalities();
  const auto H = qp_.H.topLeftCorner(nx, nx);
  const auto g = qp_.g.head(nx);
  const auto A_eq = qp_.A_eq.topLeftCorner(m_eq, nx);
  const auto b_eq = qp_.b_eq.head(m_eq);
  const auto x_lower = qp_.x_lower.head(nx);
  const auto x_upper = qp_.x_upper.head(nx);
  qp::DenseQpSolver& solver = *solvers_[static_cast<std::size_t>(layout.nc)];
  const qp::QpProblem problem{H,
                              g,
                              A_eq,
                              b_eq,
                              qp_.C.topLeftCorner(m_in, nx),
                              qp_.c_lower.head(m_in),
                              qp_.c_upper.head(m_in),
                              x_lower,
                              x_upper};
  const auto t_solve = std::chrono::steady_clock::now();
  const qp::QpResult* solved = &solver.solve(problem);
  out.dampers_relaxed = false;
  out.dampers_softened = false;
  if (!solved->optimal() && m_in > n) {
    // The damper rows can contradict the torque limits (a link already inside its safety
    // distance asks for more separating acceleration than the motors give). First the rows
    // keep only their "no faster approach" half: a row asking for separation is lowered to
    // asking for none. It happens at every lift-off (the sole, 3 mm off the floor, is inside the
    // 1-cm safety distance) and while a foot is held against the kerb; dropping every row at
    // once (below) made the torques alternate tick by tick between two solutions 130-440 N·m
    // apart, and the stance foot walked 7 cm off its placement.
    auto damper_lower = qp_.c_lower.segment(n, m_in - n);
    bool separating = false;
    for (Eigen::Index i = 0; i < damper_lower.size(); ++i) {
      if (damper_lower[i] > 0.0) {
        damper_lower[i] = 0.0;
        separating = true;
      }
    }
    if (separating) {
      const int iterations = solved->iterations();
      solved = &solver.solve(problem);
      out.iterations_relaxed_first = iterations;
      out.dampers_softened = true;
    }
  }
  if (!solved->optimal() && m_in > n) {
    // Still infeasible. Holding a stale torque through a dynamic phase drops the robot, so the
    // tick is solved again with the torque limits only: collision avoidance is lost for one
    // tick instead of control.
    const int iterations = solved->iterations();
    const qp::QpProblem relaxed{H,
                                g,
                                A_eq,
                                b_eq,
                                qp_.C.topLeftCorner(n, nx),
                                qp_.c_lower.head(n),
                                qp_.c_upper.head(n),
                                x_lower,
                                x_upper};
    solved = &solver.solve(relaxed);
    out.iterations_relaxed_first = iterations;
    out.dampers_relaxed = true;
  }
  if (!solved->optimal() && m_in > 0) {
    // Still infeasible: the torque limits themselves cannot be met with the contacts held (a
    // stretched leg under load). The plant saturates torques anyway; a saturated but consistent
    // command keeps the robot under control where a held stale one does not.
    const qp::QpProblem unconstrained{H,
                                      g,
                                      A_eq,
                                      b_eq,
                                      qp_.C.topLeftCorner(0, nx),
                                      qp_.c_lower.head(0),
                                      qp_.c_upper.head(0),
                                      x_lower,
                                      x_upper};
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
  return result;
}

}  // namespace mindstep::controller
