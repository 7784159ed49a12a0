#include "controller/fsm.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "controller/config_check.h"
#include "controller/support_polygon.h"

namespace mindstep::controller {

namespace {
bool finite_nonneg(double v) { return std::isfinite(v) && v >= 0.0; }
bool finite_pos(double v) { return std::isfinite(v) && v > 0.0; }
// m: below this the releasing contact is under the capture point and the moment balance of
// release_load_floor degenerates; the floor then grows at most 1 per 5 cm short of the margin.
constexpr double kMinReleaseLever = 0.05;
}  // namespace

void FsmConfig::validate() const {
  require_field("FsmConfig", finite_nonneg(release_force), "release_force", release_force,
                "a finite value >= 0 (N)");
  require_field("FsmConfig", finite_pos(release_com_distance), "release_com_distance",
                release_com_distance, "a finite value > 0 (m)");
  require_field("FsmConfig", finite_nonneg(release_support_margin), "release_support_margin",
                release_support_margin, "a finite value >= 0 (m)");
  require_field("FsmConfig",
                std::isfinite(com_support_margin) && com_support_margin >= release_support_margin,
                "com_support_margin", com_support_margin,
                "a finite value >= release_support_margin (m)");
  require_field("FsmConfig", finite_nonneg(touchdown_press_rate), "touchdown_press_rate",
                touchdown_press_rate, "a finite value >= 0 (m/s)");
  require_field(
      "FsmConfig", std::isfinite(touchdown_max_depth) && touchdown_max_depth >= touchdown_depth,
      "touchdown_max_depth", touchdown_max_depth, "a finite value >= touchdown_depth (m)");
  require_field("FsmConfig", finite_pos(contact_force) && contact_force > release_force,
                "contact_force", contact_force, "a finite value > release_force (N)");
  require_field("FsmConfig", finite_pos(contact_speed), "contact_speed", contact_speed,
                "a finite value > 0 (m/s)");
  require_field("FsmConfig", finite_pos(placement_distance), "placement_distance",
                placement_distance, "a finite value > 0 (m)");
  require_field("FsmConfig", finite_pos(placement_height), "placement_height", placement_height,
                "a finite value > 0 (m)");
  require_field("FsmConfig", finite_pos(placement_tilt) && placement_tilt < M_PI, "placement_tilt",
                placement_tilt, "a finite value in (0, pi) (rad)");
  require_field("FsmConfig", finite_nonneg(touchdown_depth), "touchdown_depth", touchdown_depth,
                "a finite value >= 0 (m)");
  require_field("FsmConfig", finite_pos(touchdown_radius), "touchdown_radius", touchdown_radius,
                "a finite value > 0 (m)");
  require_field("FsmConfig", finite_nonneg(touchdown_clearance), "touchdown_clearance",
                touchdown_clearance, "a finite value >= 0 (m)");
  require_field("FsmConfig", finite_nonneg(confirm_time), "confirm_time", confirm_time,
                "a finite value >= 0 (s)");
  require_field("FsmConfig", finite_pos(stall_speed), "stall_speed", stall_speed,
                "a finite value > 0 (m/s)");
  require_field("FsmConfig", finite_pos(stall_time), "stall_time", stall_time,
                "a finite value > 0 (s)");
  require_field("FsmConfig", finite_pos(stall_distance), "stall_distance", stall_distance,
                "a finite value > 0 (m)");
  require_field("FsmConfig", operator_state >= -1, "operator_state", operator_state,
                "a plan state index, or -1 (none)");
  require_field("FsmConfig", finite_nonneg(operator_after_s), "operator_after_s", operator_after_s,
                "a finite value >= 0 (s; 0: only the operator)");
  waypoint.validate();
}

const char* fsm_phase_name(FsmPhase phase) {
  switch (phase) {
    case FsmPhase::ShiftCom:
      return "Shift CoM";
    case FsmPhase::MoveToWaypoint:
      return "Move contact link to way-point";
    case FsmPhase::MoveToGoal:
      return "Move contact link to goal";
    case FsmPhase::Done:
      return "Done";
  }
  return "?";
}

const char* command_result_name(CommandResult result) {
  switch (result) {
    case CommandResult::None:
      return "none";
    case CommandResult::Applied:
      return "applied";
    case CommandResult::NotMoving:
      return "ignored: not in Move contact link";
    case CommandResult::Paused:
      return "ignored: paused";
    case CommandResult::Invalid:
      return "ignored: not in {-1, 0, +1}";
  }
  return "?";
}

FsmInput::FsmInput(const robot::RobotModel& robot)
    : normal_force(Eigen::VectorXd::Zero(static_cast<Eigen::Index>(robot.surfaces.size()))),
      surface_position(robot.surfaces.size(), Eigen::Vector3d::Zero()),
      surface_velocity(robot.surfaces.size(), Eigen::Vector3d::Zero()),
      surface_rotation(robot.surfaces.size(), Eigen::Matrix3d::Identity()) {}

Fsm::Fsm(const plans::ContactPlan& plan, const robot::RobotModel& robot, const robot::Scene& scene,
         const FsmConfig& config)
    : plan_(plan), config_(config), waypoint_((config.validate(), config.waypoint)) {
  plans::validate_contact_plan(plan_, robot, scene);
  if (config_.operator_state >= 0 &&
      (static_cast<std::size_t>(config_.operator_state) >= plan_.states.size() ||
       plan_.states[static_cast<std::size_t>(config_.operator_state)].transition !=
           plans::TransitionType::AddContact)) {
    throw std::invalid_argument(
        "FsmConfig.operator_state = " + std::to_string(config_.operator_state) + ": plan '" +
        plan_.plan_id + "' has no contact-adding transition to that state");
  }
  for (const robot::ContactSurface& s : robot.surfaces) {
    robot_surfaces_.push_back(s.name);
    surface_half_.emplace_back(s.half_x, s.half_y);
  }
  n_surfaces_ = robot_surfaces_.size();
  const auto scene_index = [&scene](const std::string& name) {
    for (std::size_t i = 0; i < scene.surfaces.size(); ++i) {
      if (scene.surfaces[i].name == name) return static_cast<int>(i);
    }
    return -1;  // unreachable: the plan was validated
  };
  for (const plans::PlanState& s : plan_.states) {
    StateContacts sc;
    for (const plans::ContactPlacement& c : s.contacts) {
      sc.contacts.push_back({robot_surface_index(c.robot_surface), scene_index(c.scene_surface),
                             plans::placement_pose(scene, c)});
    }
    max_contacts_ = std::max(max_contacts_, sc.contacts.size());
    state_contacts_.push_back(std::move(sc));
    moved_index_.push_back(s.moved_surface.empty() ? -1 : robot_surface_index(s.moved_surface));
    const plans::ContactPlacement* moved = s.find_contact(s.moved_surface);
    if (moved != nullptr) {
      const Eigen::Isometry3d surface = scene.surface_in_world(moved->scene_surface);
      moved_goal_.push_back(plans::placement_pose(scene, *moved));
      moved_normal_.push_back(surface.linear().col(2));
      moved_x_.push_back(surface.linear().col(0));
      moved_scene_.push_back(scene_index(moved->scene_surface));
    } else {
      moved_scene_.push_back(-1);
      moved_goal_.push_back(Eigen::Isometry3d::Identity());
      moved_normal_.push_back(Eigen::Vector3d::UnitZ());
      moved_x_.push_back(Eigen::Vector3d::UnitX());
    }
  }
  corners_.resize(4 * max_contacts_);
  hull_.resize(4 * max_contacts_ + 1);
  if (plan_.states.size() > 1) {
    k_ = 1;
    phase_ = plan_.states[1].transition == plans::TransitionType::RemoveContact
                 ? FsmPhase::ShiftCom
                 : FsmPhase::MoveToWaypoint;
  }
  com_target_ = plan_.states[k_].com;  // until the first transition begins with measurements
}

std::size_t Fsm::support_hull(const FsmInput& in, std::size_t k, double& height) {
  const std::vector<ActiveContact>& contacts = state_contacts_[k].contacts;
  std::size_t n = 0;
  height = 0.0;
  for (const ActiveContact& c : contacts) {
    const auto s = static_cast<std::size_t>(c.robot_surface);
    const Eigen::Matrix3d& r = in.surface_rotation[s];
    // The robot surface's outward normal points into the scene: down for a supporting contact.
    if (-r(2, 2) < std::cos(M_PI / 4.0)) return 0;
    const Eigen::Vector3d& p = in.surface_position[s];
    const Eigen::Vector2d& half = surface_half_[s];
    for (const double sx : {-1.0, 1.0}) {
      for (const double sy : {-1.0, 1.0}) {
        corners_[n++] = (p + r.col(0) * (sx * half.x()) + r.col(1) * (sy * half.y())).head<2>();
      }
    }
    height += p.z();
  }
  if (n == 0) return 0;
  height /= static_cast<double>(contacts.size());
  return convex_hull(std::span(corners_.data(), n), std::span(hull_));
}

double Fsm::capture_point_margin(const FsmInput& in, std::size_t k) {
  double height = 0.0;
  const std::size_t h = support_hull(in, k, height);
  if (h == 0) return std::numeric_limits<double>::infinity();
  // Linear inverted pendulum: ω = √(g / h); the capture point is where the CoM comes to rest.
  const double omega = std::sqrt(9.81 / std::max(0.1, in.com.z() - height));
  capture_point_ = in.com.head<2>() + in.com_velocity.head<2>() / omega;
  return signed_distance_inside(std::span<const Eigen::Vector2d>(hull_.data(), h), capture_point_);
}

Eigen::Vector3d Fsm::stall_target() const {
  return phase_ == FsmPhase::MoveToGoal ? Eigen::Vector3d(moved_goal_[k_].translation())
                                        : waypoint_.position();
}

void Fsm::update_com_target(const FsmInput& in) {
  // The contacts that carry the robot through the transition: the remaining ones of a removal,
  // the current ones during a move; where they are now (a loaded foot can still slip and turn
  // a little). Done keeps the last target.
  if (phase_ == FsmPhase::Done) return;
  com_target_ = supported_com(in, phase_ == FsmPhase::ShiftCom ? k_ : k_ - 1);
}

Eigen::Vector3d Fsm::supported_com(const FsmInput& in, std::size_t support) {
  Eigen::Vector3d com = plan_.states[k_].com;
  double height = 0.0;
  const std::size_t h = support_hull(in, support, height);
  if (h < 3) return com;
  // Push the point in across the edge it is closest to (or beyond), a few times for a corner.
  Eigen::Vector2d p = com.head<2>();
  for (int iteration = 0; iteration < 8; ++iteration) {
    double nearest = std::numeric_limits<double>::infinity();
    Eigen::Vector2d inward = Eigen::Vector2d::Zero();
    for (std::size_t i = 0; i < h; ++i) {
      const Eigen::Vector2d edge = hull_[(i + 1) % h] - hull_[i];
      const double length = edge.norm();
      if (length <= 0.0) continue;
      const Eigen::Vector2d normal(-edge.y() / length, edge.x() / length);  // left of the edge
      const double d = normal.dot(p - hull_[i]);
      if (d < nearest) {
        nearest = d;
        inward = normal;
      }
    }
    if (nearest >= config_.com_support_margin - 1e-9) break;
    p += (config_.com_support_margin - nearest) * inward;
  }
  com.head<2>() = p;
  return com;
}

int Fsm::robot_surface_index(const std::string& name) const {
  for (std::size_t i = 0; i < robot_surfaces_.size(); ++i) {
    if (robot_surfaces_[i] == name) return static_cast<int>(i);
  }
  return -1;
}

FsmOutput Fsm::make_output() const {
  FsmOutput out;
  out.active_contacts.reserve(max_contacts_);
  out.posture_joint_target = Eigen::VectorXd::Zero(plan_.states.front().joint_position.size());
  return out;
}

void Fsm::begin_transition(const FsmInput& in) {
  started_ = true;
  touching_down_ = false;
  settle_ = false;
  press_depth_ = config_.touchdown_depth;
  condition_since_ = -1.0;
  progress_since_ = -1.0;
  stalled_ = false;
  if (phase_ == FsmPhase::MoveToWaypoint) {
    const auto m = static_cast<std::size_t>(moved_index_[k_]);
    waypoint_.reset(in.surface_position[m], moved_goal_[k_].translation(), moved_normal_[k_],
                    moved_x_[k_]);
    hold_position_ = in.surface_position[m];
    move_start_ = in.time;
  }
}

void Fsm::finish_transition(const FsmInput& in, FsmOutput& out) {
  if (phase_ == FsmPhase::ShiftCom) {
    out.contact_removed = moved_index_[k_];
  } else {
    out.contact_added = moved_index_[k_];
  }
  ++k_;
  if (k_ >= plan_.states.size()) {
    k_ = plan_.states.size() - 1;
    phase_ = FsmPhase::Done;
    stalled_ = false;
    return;
  }
  phase_ = plan_.states[k_].transition == plans::TransitionType::RemoveContact
               ? FsmPhase::ShiftCom
               : FsmPhase::MoveToWaypoint;
  begin_transition(in);
}

void Fsm::check_input_sizes(const FsmInput& in) const {
  const auto n = static_cast<Eigen::Index>(n_surfaces_);
  if (in.normal_force.size() != n || in.surface_position.size() != n_surfaces_ ||
      in.surface_velocity.size() != n_surfaces_ || in.surface_rotation.size() != n_surfaces_) {
    throw std::invalid_argument(
        "Fsm::tick: input sized for " + std::to_string(in.normal_force.size()) + " forces, " +
        std::to_string(in.surface_position.size()) + " positions, " +
        std::to_string(in.surface_velocity.size()) + " velocities, " +
        std::to_string(in.surface_rotation.size()) + " rotations; the robot has " +
        std::to_string(n_surfaces_) + " surfaces");
  }
}

void Fsm::update_support_measures(const FsmInput& in) {
  update_com_target(in);
  support_distance_ = phase_ == FsmPhase::ShiftCom ? capture_point_margin(in, k_) : 0.0;
}

void Fsm::take_pause_requests(const FsmInput& in, int m) {
  if (pause_request_ && !paused_ && phase_ != FsmPhase::Done) {
    paused_ = true;
    if (m >= 0) hold_position_ = in.surface_position[static_cast<std::size_t>(m)];
  }
  if (resume_request_ && paused_) {
    paused_ = false;
    // Time spent paused must not count towards completion or stall.
    condition_since_ = -1.0;
    progress_since_ = -1.0;
  }
  pause_request_ = resume_request_ = false;
}

void Fsm::take_command(const FsmInput& in, bool moving, FsmOutput& out) {
  if (!in.has_command) return;
  if (paused_) {
    out.command = CommandResult::Paused;
  } else if (!moving) {
    out.command = CommandResult::NotMoving;
  } else {
    out.waypoint_status = waypoint_.apply_command(in.command);
    out.command = out.waypoint_status.clip == WaypointClip::InvalidCommand ? CommandResult::Invalid
                                                                           : CommandResult::Applied;
    // A moved way-point is a new target: the stall window starts again from it.
    if (out.command == CommandResult::Applied) {
      progress_since_ = -1.0;
      stalled_ = false;
    }
  }
}

bool Fsm::shift_com_complete(const FsmInput& in) const {
  return in.normal_force[moved_index_[k_]] < config_.release_force &&
         (in.com - com_target_).norm() < config_.release_com_distance &&
         support_distance_ >= config_.release_support_margin;
}

bool Fsm::on_placement(const FsmInput& in, int s, const Eigen::Isometry3d& placement) const {
  const auto si = static_cast<std::size_t>(s);
  const Eigen::Vector3d n = placement.linear().col(2);
  const Eigen::Vector3d offset = in.surface_position[si] - placement.translation();
  const double height = offset.dot(n);
  return std::abs(height) <= config_.placement_height &&
         (offset - height * n).norm() <= config_.placement_distance &&
         in.surface_rotation[si].col(2).dot(n) >= std::cos(config_.placement_tilt);
}

bool Fsm::contacts_established(const FsmInput& in, std::size_t k, int& surface) const {
  for (const ActiveContact& c : state_contacts_[k].contacts) {
    const auto s = static_cast<std::size_t>(c.robot_surface);
    if (in.normal_force[c.robot_surface] <= config_.release_force ||
        in.surface_velocity[s].norm() >= config_.contact_speed ||
        !on_placement(in, c.robot_surface, c.pose)) {
      surface = c.robot_surface;
      return false;
    }
  }
  surface = -1;
  return true;
}

bool Fsm::move_contact_link(const FsmInput& in, int m, double dt, FsmOutput& out) {
  const auto mi = static_cast<std::size_t>(m);
  const Eigen::Vector3d& p = in.surface_position[mi];
  const double speed = in.surface_velocity[mi].norm();
  if (phase_ == FsmPhase::MoveToWaypoint && held_for_operator()) {
    if (config_.operator_after_s > 0.0 && in.time - move_start_ >= config_.operator_after_s) {
      start_touchdown(out);
      out.forced = true;
    }
  } else if (phase_ == FsmPhase::MoveToWaypoint && waypoint_.crossed(p)) {
    start_touchdown(out);
  }
  bool condition = false;
  if (phase_ == FsmPhase::MoveToGoal) {
    condition = in.normal_force[m] > config_.contact_force && speed < config_.contact_speed &&
                on_placement(in, m, moved_goal_[k_]);
    update_touchdown(in, m, dt);
  }
  update_stall(in, p, out);
  return condition;
}

bool Fsm::held_for_operator() const {
  return config_.operator_state >= 0 && k_ == static_cast<std::size_t>(config_.operator_state);
}

void Fsm::start_touchdown(FsmOutput& out) {
  phase_ = FsmPhase::MoveToGoal;
  out.threshold_crossed = true;
  progress_since_ = -1.0;  // a new target
  stalled_ = false;
}

void Fsm::update_touchdown(const FsmInput& in, int m, double dt) {
  const Eigen::Vector3d& p = in.surface_position[static_cast<std::size_t>(m)];
  // Touch-down: over the placement, or touching the surface near it (a link can land a
  // little off the placement, where friction holds it), the target goes beneath the
  // surface; aiming above a link resting there would never establish the contact. A touch
  // farther away (a corner grazing the step's edge) does not count, and a link that slides
  // off its placement is lifted back above it.
  const Eigen::Vector3d& n = moved_normal_[k_];
  const Eigen::Vector3d offset = p - moved_goal_[k_].translation();
  const double along_surface = (offset - offset.dot(n) * n).norm();
  // A link stalled above its goal but near it (within 3 touchdown_radius) is set down
  // where it is, and stays aimed down while it stays that near: on stair_kerb the second
  // foot hovered 4 cm above the tread, 1.5 cm past its placement, unable to come back the
  // last 5 mm to touchdown_radius (for 25 s in one DDS run).
  const bool near = along_surface <= 3.0 * config_.touchdown_radius;
  if (stalled_ && near) settle_ = true;
  if (!near) settle_ = false;
  touching_down_ = along_surface <= config_.touchdown_radius ||
                   (in.normal_force[m] > config_.release_force && near) || settle_;
  // Pressing on: a PD target a fixed depth beneath the surface pushes with only the
  // moving limb's small effective mass times the tracking stiffness times that depth (a
  // few N), and a contact added at that load lets the foot slip and spin once the weight
  // comes onto it; the target therefore sinks further while the link touches but is not
  // yet loaded to contact_force.
  if (!touching_down_) {
    press_depth_ = config_.touchdown_depth;
  } else if (in.normal_force[m] > config_.release_force &&
             in.normal_force[m] < config_.contact_force) {
    press_depth_ =
        std::min(press_depth_ + config_.touchdown_press_rate * dt, config_.touchdown_max_depth);
  }
}

void Fsm::update_stall(const FsmInput& in, const Eigen::Vector3d& p, FsmOutput& out) {
  const double distance = (p - stall_target()).norm();
  if (progress_since_ < 0.0 ||
      distance <= progress_distance_ - config_.stall_speed * config_.stall_time ||
      distance <= config_.stall_distance) {
    progress_since_ = in.time;
    progress_distance_ = distance;
    stalled_ = false;
  } else if (!stalled_ && in.time - progress_since_ >= config_.stall_time) {
    stalled_ = true;
    out.stall_detected = true;
  }
}

void Fsm::confirm_completion(bool condition, const FsmInput& in, FsmOutput& out) {
  if (!condition) {
    condition_since_ = -1.0;
    return;
  }
  if (condition_since_ < 0.0) condition_since_ = in.time;
  if (in.time - condition_since_ >= config_.confirm_time) finish_transition(in, out);
}

void Fsm::tick(const FsmInput& in, FsmOutput& out) {
  check_input_sizes(in);
  const double dt = last_tick_time_ < 0.0 ? 0.0 : std::max(0.0, in.time - last_tick_time_);
  last_tick_time_ = in.time;
  out.command = CommandResult::None;
  out.waypoint_status = WaypointStatus{};
  out.contact_removed = out.contact_added = -1;
  out.threshold_crossed = out.stall_detected = out.forced = false;
  out.unestablished_surface = -1;

  if (phase_ != FsmPhase::Done && !started_) {
    begin_transition(in);
  }
  // The support measures of the transition in progress: its completion test reads them.
  update_support_measures(in);
  const std::size_t k_before = k_;
  const FsmPhase phase_before = phase_;
  const bool moving = phase_ == FsmPhase::MoveToWaypoint || phase_ == FsmPhase::MoveToGoal;
  const int m = moving ? moved_index_[k_] : -1;
  take_pause_requests(in, m);
  take_command(in, moving, out);

  if (next_step_request_ && phase_ == FsmPhase::MoveToWaypoint && held_for_operator()) {
    // The operator ends the brain-controlled phase: the link goes down onto its goal.
    next_step_request_ = false;
    out.forced = true;
    start_touchdown(out);
  } else if (next_step_request_ && phase_ != FsmPhase::Done) {
    next_step_request_ = false;
    out.forced = true;
    finish_transition(in, out);  // a new move latches its hold position in begin_transition
  } else if (!paused_ && phase_ != FsmPhase::Done) {
    next_step_request_ = false;
    bool condition =
        phase_ == FsmPhase::ShiftCom ? shift_com_complete(in) : move_contact_link(in, m, dt, out);
    // The plan is Done only on a final state that stands as planned: every contact on its
    // placement, loaded and still (a contact kept from earlier may have slipped off).
    if (condition && k_ + 1 == plan_.states.size()) {
      condition = contacts_established(in, k_, out.unestablished_surface);
    }
    confirm_completion(condition, in, out);
  } else {
    next_step_request_ = false;
  }
  // A transition taken this tick: the output is about the one that has just begun.
  if (k_ != k_before || phase_ != phase_before) update_support_measures(in);
  fill_output(in, out);
}

void Fsm::fill_output(const FsmInput& in, FsmOutput& out) const {
  out.phase = phase_;
  out.paused = paused_;
  out.held_for_operator = phase_ == FsmPhase::MoveToWaypoint && held_for_operator();
  out.stalled = stalled_;
  out.target_state = static_cast<int>(k_);
  const std::size_t active = phase_ == FsmPhase::Done ? k_ : k_ - 1;
  const std::vector<ActiveContact>& contacts = state_contacts_[active].contacts;
  out.active_contacts.assign(contacts.begin(), contacts.end());

  const plans::PlanState& target = plan_.states[k_];
  out.com_target = com_target_;
  out.com_velocity.setZero();
  out.com_error = (in.com - com_target_).norm();
  out.posture_base_target.linear() = target.base_orientation.toRotationMatrix();
  out.posture_base_target.translation() = target.base_position;
  out.posture_joint_target = target.joint_position;

  const bool moving = phase_ == FsmPhase::MoveToWaypoint || phase_ == FsmPhase::MoveToGoal;
  out.moving_surface = moving ? moved_index_[k_] : -1;
  out.moving_target_velocity.setZero();
  out.moving_scene_surface = moving ? moved_scene_[k_] : -1;
  out.releasing_surface = phase_ == FsmPhase::ShiftCom ? moved_index_[k_] : -1;
  out.release_load_fraction = 1.0;
  if (phase_ == FsmPhase::ShiftCom) {
    out.support_distance = support_distance_;
    // Moment balance about the support edge: a contact `lever` behind it holds a CoM that is
    // `short` behind (the edge moved in by the margin) with short / lever of the weight.
    const double short_of_margin = config_.release_support_margin - support_distance_;
    const double lever = std::max(
        kMinReleaseLever,
        (in.surface_position[static_cast<std::size_t>(moved_index_[k_])].head<2>() - capture_point_)
            .norm());
    out.release_load_floor = std::clamp(short_of_margin / lever, 0.0, 1.0);
  } else {
    out.support_distance = out.release_load_floor = 0.0;
  }
  if (moving) {
    const Eigen::Isometry3d& goal = moved_goal_[k_];
    out.moving_goal_position = goal.translation();
    out.moving_target_orientation = Eigen::Quaterniond(goal.linear());
    if (paused_) {
      out.moving_target_position = hold_position_;
    } else if (phase_ == FsmPhase::MoveToWaypoint) {
      out.moving_target_position = waypoint_.position();
    } else {
      out.moving_target_position =
          goal.translation() +
          (touching_down_ ? -press_depth_ : config_.touchdown_clearance) * moved_normal_[k_];
    }
    const Eigen::Vector3d& p = in.surface_position[static_cast<std::size_t>(out.moving_surface)];
    out.moving_position = p;
    out.moving_distance = (p - out.moving_target_position).norm();
    out.stall_distance = (p - stall_target()).norm();
    out.waypoint = waypoint_.position();
    out.threshold_point = waypoint_.threshold_point();
    out.threshold_normal = waypoint_.threshold_normal();
    out.waypoint_height = waypoint_.height();
  } else {
    out.moving_distance = out.stall_distance = 0.0;
  }
}

}  // namespace mindstep::controller
