#include "controller/whole_body_controller.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "controller/config_check.h"

namespace mindstep::controller {

namespace {

std::string format(const char* fmt, double a, double b, double c) {
  char buffer[160];
  std::snprintf(buffer, sizeof buffer, fmt, a, b, c);
  return buffer;
}

}  // namespace

void WholeBodyControllerConfig::validate() const {
  fsm.validate();
  shaper.validate();
  balance.validate();
  qp.validate();
  require_field("WholeBodyControllerConfig",
                std::isfinite(start_position_tolerance) && start_position_tolerance > 0.0,
                "start_position_tolerance", start_position_tolerance, "a finite value > 0 (m)");
  require_field("WholeBodyControllerConfig",
                std::isfinite(start_orientation_tolerance) && start_orientation_tolerance > 0.0,
                "start_orientation_tolerance", start_orientation_tolerance,
                "a finite value > 0 (rad)");
}

const char* to_string(ControllerStatus status) {
  switch (status) {
    case ControllerStatus::kOk:
      return "ok";
    case ControllerStatus::kInvalidState:
      return "invalid state (torque held)";
    case ControllerStatus::kQpFailed:
      return "QP failed (torque held)";
  }
  return "?";
}

WholeBodyControllerInput::WholeBodyControllerInput(const robot::RobotModel& robot)
    : state(dynamics::FloatingBaseState::zero(
          static_cast<Eigen::Index>(robot.actuated_joints.size()))),
      surface_force(robot.surfaces.size(), Eigen::Vector3d::Zero()) {}

WholeBodyController::WholeBodyController(const plans::ContactPlan& plan,
                                         const robot::RobotModel& robot, const robot::Scene& scene,
                                         const WholeBodyControllerConfig& config)
    : robot_(robot),
      scene_(scene),
      config_((config.validate(), config)),
      fsm_(plan, robot_, scene_, config_.fsm),
      shaper_(config_.shaper),
      balance_(plan, config_.balance),
      qp_(std::make_unique<WholeBodyQp>(robot_, scene_, config_.qp)),
      measure_(std::make_unique<dynamics::SimbodyRobot>(robot_)),
      fsm_in_(robot_),
      nu_(Eigen::VectorXd::Zero(measure_->num_velocities())) {
  for (const robot::ContactSurface& s : robot_.surfaces) {
    surface_link_.push_back(measure_->link_index(s.frame));
  }
}

WholeBodyController::~WholeBodyController() = default;

void WholeBodyController::check_initial_state(const dynamics::FloatingBaseState& state) const {
  if (!qp_->state_valid(state)) {
    throw std::invalid_argument("initial robot state: not finite, or not sized for the robot's " +
                                std::to_string(robot_.actuated_joints.size()) + " joints");
  }
  dynamics::SimbodyRobot probe(robot_);
  probe.set_state(state);
  const plans::PlanState& first = fsm_.plan().states.front();
  for (const plans::ContactPlacement& c : first.contacts) {
    const robot::ContactSurface& s = robot_.surface(c.robot_surface);
    const Eigen::Isometry3d actual = probe.link_pose(probe.link_index(s.frame)) * s.pose;
    const Eigen::Isometry3d planned = plans::placement_pose(scene_, c);
    const double distance = (actual.translation() - planned.translation()).norm();
    const double angle = Eigen::AngleAxisd(actual.linear() * planned.linear().transpose()).angle();
    if (distance > config_.start_position_tolerance ||
        angle > config_.start_orientation_tolerance) {
      throw std::invalid_argument(
          "plan '" + fsm_.plan().plan_id + "' states[0]: robot surface " + c.robot_surface +
          " is " + format("%.3f m and %.3f rad from its placement on ", distance, angle, 0.0) +
          c.scene_surface +
          format(" (tolerance %.3f m, %.3f rad): the plan does not start where the robot is",
                 config_.start_position_tolerance, config_.start_orientation_tolerance, 0.0));
    }
  }
}

WholeBodyControllerOutput WholeBodyController::make_output() const {
  WholeBodyControllerOutput out;
  out.fsm = fsm_.make_output();
  out.qp = qp_->make_output();
  return out;
}

void WholeBodyController::update(const WholeBodyControllerInput& in,
                                 WholeBodyControllerOutput& out) {
  if (in.surface_force.size() != robot_.surfaces.size()) {
    throw std::invalid_argument(
        "WholeBodyController::update: " + std::to_string(in.surface_force.size()) +
        " surface forces; the robot has " + std::to_string(robot_.surfaces.size()) + " surfaces");
  }
  const auto t0 = std::chrono::steady_clock::now();
  bool forces_finite = true;
  for (const Eigen::Vector3d& f : in.surface_force) forces_finite = forces_finite && f.allFinite();
  if (!qp_->state_valid(in.state) || !forces_finite || !std::isfinite(in.time)) {
    // Neither the FSM nor the QP sees a garbage measurement: the last torque is held.
    qp_->hold(WbcStatus::kInvalidState, out.qp);
    out.qp.iterations = 0;
    out.qp.solve_time = 0.0;
    out.status = ControllerStatus::kInvalidState;
    out.tick_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return;
  }

  // Measurements for the FSM: surface positions and velocities by forward kinematics of the
  // measured state, normal forces from the measured wrenches.
  measure_->set_state(in.state);
  in.state.generalized_velocity(nu_);
  fsm_in_.time = in.time;
  fsm_in_.com = measure_->center_of_mass();
  fsm_in_.com_velocity = measure_->center_of_mass_velocity();
  for (std::size_t i = 0; i < robot_.surfaces.size(); ++i) {
    const robot::ContactSurface& s = robot_.surfaces[i];
    const Eigen::Isometry3d pose = measure_->link_pose(surface_link_[i]) * s.pose;
    fsm_in_.surface_position[i] = pose.translation();
    fsm_in_.surface_rotation[i] = pose.linear();
    fsm_in_.surface_velocity[i] =
        measure_->frame_velocity(surface_link_[i], s.pose.translation()).head<3>();
    // The scene pushes against the robot surface's outward normal.
    fsm_in_.normal_force[static_cast<Eigen::Index>(i)] =
        -in.surface_force[i].dot(pose.linear().col(2));
  }
  fsm_in_.has_command = in.has_command;
  fsm_in_.command = in.command;

  if (!started_) {
    shaper_.reset(fsm_in_.com, in.state.joint_positions, in.state.base_orientation);
    started_ = true;
    last_time_ = in.time;
  }
  fsm_.tick(fsm_in_, out.fsm);
  balance_.check(fsm_in_, in.state.base_orientation * Eigen::Vector3d::UnitZ(), out.fsm);
  out.balance = balance_.report();
  if (config_.upright_base) {
    const Eigen::Matrix3d& r = out.fsm.posture_base_target.linear();
    const double yaw = std::atan2(r(1, 0), r(0, 0));
    out.fsm.posture_base_target.linear() =
        Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  }
  const double dt = in.time > last_time_ ? in.time - last_time_ : config_.qp.time_step;
  last_time_ = in.time;
  Eigen::Vector3d moving_position = Eigen::Vector3d::Zero();
  Eigen::Quaterniond moving_orientation = Eigen::Quaterniond::Identity();
  if (out.fsm.moving_surface >= 0) {
    const auto m = static_cast<std::size_t>(out.fsm.moving_surface);
    moving_position = fsm_in_.surface_position[m];
    moving_orientation = Eigen::Quaterniond(fsm_in_.surface_rotation[m]);
  }
  shaper_.shape(out.fsm, moving_position, moving_orientation, dt);

  qp_->update(in.state, out.fsm, out.qp);
  out.status =
      out.qp.status == WbcStatus::kOk ? ControllerStatus::kOk : ControllerStatus::kQpFailed;
  out.tick_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace mindstep::controller
