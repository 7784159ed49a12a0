#pragma once
// Configuration of the mindstep-controller process (the `controller:` section). Everything the
// whole-body controller core takes (FSM thresholds, way-point h and δh of eq. 8–9, QP weights and
// gains) can be set here; what is absent keeps the core's default. The fields are declared once,
// in the Serialize functions below (loading, --help and the dump come from them).

#include <filesystem>
#include <string>

#include "common/config.h"
#include "common/config_archive.h"
#include "controller/whole_body_controller.h"

namespace mindstep::controller {

enum class NodeTimeMode { RealTime, Lockstep };

inline const common::Choices<NodeTimeMode> kNodeTimeModes{
    {{"realtime", NodeTimeMode::RealTime}, {"lockstep", NodeTimeMode::Lockstep}}};

/// When a decoder command takes effect. Wall: on the first tick after it arrives. Eeg (lockstep
/// only): at its EEG time (DecoderOutput.source_time_ns on the robot's clock) — each tick waits
/// until the decoder has decided past the tick's time, so a brain-in-the-loop run is repeatable.
enum class CommandClock { Wall, Eeg };

inline const common::Choices<CommandClock> kCommandClocks{
    {{"wall", CommandClock::Wall}, {"eeg", CommandClock::Eeg}}};

/// `controller.waypoint`: eq. 8–9.
template <class Archive>
void Serialize(Archive* a, WaypointConfig& w) {
  a->Visit("height", &w.height, "h of eq. 8: default way-point height along v, m");
  a->Visit("height_step", &w.height_step, "δh of eq. 9: height change per command c_t = ±1, m");
  a->Visit("min_height", &w.min_height, "lowest way-point height, m (<= height)");
  a->Visit("max_height", &w.max_height, "highest way-point height, m (>= height)");
  a->Visit("threshold_fraction", &w.threshold_fraction,
           "threshold plane through P_s + fraction (P_w - P_s), in (0, 1]");
}

/// `controller.fsm`: the transition thresholds (the way-point has its own section).
template <class Archive>
void Serialize(Archive* a, FsmConfig& f) {
  a->Visit("release_force", &f.release_force,
           "Shift CoM ends below this normal force on the contact to remove, N");
  a->Visit("release_com_distance", &f.release_com_distance,
           "... with the CoM within this of its target, m");
  a->Visit("release_support_margin", &f.release_support_margin,
           "... and the capture point this far inside the remaining support, m");
  a->Visit("com_support_margin", &f.com_support_margin,
           "CoM target kept this far inside the carrying support, m (>= release_support_margin)");
  a->Visit("contact_force", &f.contact_force, "Move contact link ends above this normal force, N");
  a->Visit("contact_speed", &f.contact_speed, "... with the moving surface slower than this, m/s");
  a->Visit("touchdown_depth", &f.touchdown_depth,
           "touching down, first aim this far beneath the goal surface, m");
  a->Visit("touchdown_radius", &f.touchdown_radius,
           "... within this of the goal along the surface, m");
  a->Visit("touchdown_clearance", &f.touchdown_clearance,
           "... else aim this far above the goal, m");
  a->Visit("touchdown_press_rate", &f.touchdown_press_rate,
           "touching but underloaded: sink the target at this rate, m/s");
  a->Visit("touchdown_max_depth", &f.touchdown_max_depth,
           "... down to this depth beneath the surface, m");
  a->Visit("confirm_time", &f.confirm_time,
           "a release / contact condition must hold this long, s (0: one tick)");
  a->Visit("stall_speed", &f.stall_speed,
           "stall: mean approach speed to the target below this, m/s ...");
  a->Visit("stall_time", &f.stall_time, "... over this long, s ...");
  a->Visit("stall_distance", &f.stall_distance, "... farther than this from the target, m");
  a->Visit("placement_distance", &f.placement_distance,
           "a contact is established within this of its placement along the surface, m ...");
  a->Visit("placement_height", &f.placement_height, "... and this along its normal, m ...");
  a->Visit("placement_tilt", &f.placement_tilt, "... and its normal within this, rad");
  a->Visit("operator_state", &f.operator_state,
           "brain-controlled phase: the adding transition to this plan state holds at the "
           "way-point until the operator's next step; -1: none");
  a->Visit("operator_after_s", &f.operator_after_s,
           "... or until it has moved this long, s (0: only the operator)");
}

/// `controller.balance`: when the robot counts as fallen (the run ends with outcome "fell").
template <class Archive>
void Serialize(Archive* a, BalanceMonitorConfig& b) {
  a->Visit("max_tilt", &b.max_tilt, "fallen: the base tilted more than this, rad");
  a->Visit("max_com_drop", &b.max_com_drop,
           "fallen: the CoM more than this below the plan's lowest CoM, m");
  a->Visit("max_contact_offset", &b.max_contact_offset,
           "fallen: an active contact more than this from its placement, m");
}

/// `controller.shaper`: the reference shaping of CoM, posture and moving link.
template <class Archive>
void Serialize(Archive* a, ReferenceShaperConfig& r) {
  a->Visit("com_bandwidth", &r.com_bandwidth, "ω of the CoM reference, rad/s");
  a->Visit("com_max_speed", &r.com_max_speed, "speed limit of the CoM reference, m/s");
  a->Visit("com_max_acceleration", &r.com_max_acceleration,
           "acceleration limit of the CoM reference, m/s^2");
  a->Visit("posture_bandwidth", &r.posture_bandwidth, "ω of the posture blend, rad/s");
  a->Visit("moving_bandwidth", &r.moving_bandwidth, "ω of the moving-link reference, rad/s");
  a->Visit("moving_max_speed", &r.moving_max_speed,
           "speed limit of the moving-link reference, m/s");
  a->Visit("moving_max_acceleration", &r.moving_max_acceleration,
           "acceleration limit of the moving-link reference, m/s^2");
  a->Visit("release_progress", &r.release_progress,
           "CoM progress at which the contact to remove is fully unloaded, in (0, 1]");
}

/// `controller.qp`: task weights and gains of the whole-body QP.
template <class Archive>
void Serialize(Archive* a, WholeBodyQpConfig& q) {
  a->Visit("com_weight", &q.com_weight, "CoM task weight");
  a->Visit("com_kp", &q.com_kp, "CoM task stiffness, 1/s^2");
  a->Visit("com_kd", &q.com_kd, "CoM task damping, 1/s");
  a->Visit("moving_weight", &q.moving_weight, "moving-link task weight");
  a->Visit("moving_position_kp", &q.moving_position_kp, "moving-link position stiffness, 1/s^2");
  a->Visit("moving_position_kd", &q.moving_position_kd, "moving-link position damping, 1/s");
  a->Visit("moving_orientation_kp", &q.moving_orientation_kp,
           "moving-link orientation stiffness, 1/s^2");
  a->Visit("moving_orientation_kd", &q.moving_orientation_kd,
           "moving-link orientation damping, 1/s");
  a->Visit("base_orientation_weight", &q.base_orientation_weight, "base orientation task weight");
  a->Visit("posture_weight", &q.posture_weight, "posture task weight");
  a->Visit("posture_kp", &q.posture_kp, "posture task stiffness, 1/s^2");
  a->Visit("posture_kd", &q.posture_kd, "posture task damping, 1/s");
  a->Visit("contact_damping", &q.contact_damping, "contact surface velocity gain, 1/s");
  a->Visit("contact_tilt_gain", &q.contact_tilt_gain, "contact surface flattening gain, 1/s^2");
  a->Visit("friction_margin", &q.friction_margin, "μ' = margin · μ, in (0, 1]");
  a->Visit("torque_limit_fraction", &q.torque_limit_fraction,
           "torque limits = fraction · URDF effort, in (0, 1]");
  a->Visit("self_collision_avoidance", &q.self_collision_avoidance,
           "self-collision velocity dampers");
  a->Visit("scene_collision_avoidance", &q.scene_collision_avoidance,
           "scene-collision velocity dampers");
}

struct ControllerNodeConfig {
  std::filesystem::path robot;      ///< robot manifest
  std::filesystem::path scene;      ///< scene file
  std::filesystem::path plan_file;  ///< contact plan file; empty: wait for the planner's topic
  std::string robot_id = "hrp2";
  std::string controller_id = "controller";
  NodeTimeMode mode = NodeTimeMode::RealTime;
  /// Subscribe the decoder's output and apply its c_t to the way-point (eq. 9).
  bool use_decoder = true;
  CommandClock command_clock = CommandClock::Wall;
  /// command_clock eeg: a tick waits at most this long (wall clock, s) for the decoder to pass
  /// its time (the first tick also waits through the decoder's calibration and training).
  double decoder_timeout_s = 300.0;
  /// ControllerStatus publication period, s (robot time).
  double status_period_s = 0.01;
  /// After the plan is done, hold for this long (robot time, s) and exit 0 with the summary;
  /// 0: run until stopped.
  double exit_after_done_s = 2.0;
  /// Give up (exit 1 with the summary) when the plan is not done after this robot time, s
  /// (0: never). A stalled step (Figure 9) is reported when it ends the run.
  double give_up_after_s = 0.0;
  /// How long to wait for the first robot state (and the plan), s.
  double start_timeout_s = 30.0;
  /// After the first state: the robot-state stream counts as lost (exit 1 with the summary) when
  /// no state arrives for this long, s (wall clock).
  double state_timeout_s = 5.0;
  /// Written at the end: outcome, timings and the final measured pose (key: value lines).
  std::filesystem::path summary_file;
  WholeBodyControllerConfig core;

  template <class Archive>
  void Serialize(Archive* a) {
    using common::Range;
    a->Visit(MINDSTEP_NVP(robot), "robot manifest", common::Required{}, common::InputPath{});
    a->Visit(MINDSTEP_NVP(scene), "scene file", common::Required{}, common::InputPath{});
    a->Visit(MINDSTEP_NVP(plan_file), "contact plan file; empty: wait for the planner's topic",
             common::InputPath{});
    a->Visit(MINDSTEP_NVP(robot_id), "key of the robot-state and torque samples");
    a->Visit(MINDSTEP_NVP(controller_id), "key of the ControllerStatus samples");
    a->Visit(MINDSTEP_NVP(mode), "time mode", kNodeTimeModes);
    a->Visit(MINDSTEP_NVP(use_decoder), "apply the decoder's c_t to the way-point (eq. 9)");
    a->Visit(MINDSTEP_NVP(command_clock),
             "wall: a command acts on the tick after it arrives; eeg (lockstep): at its EEG time, "
             "each tick waiting for the decoder to pass it",
             kCommandClocks);
    a->Visit(MINDSTEP_NVP(decoder_timeout_s),
             "command_clock eeg: wait this long for the decoder to pass a tick, s (wall clock)",
             Range::above(0));
    a->Visit(MINDSTEP_NVP(status_period_s), "ControllerStatus period, s (robot time)",
             Range::above(0));
    a->Visit(MINDSTEP_NVP(exit_after_done_s),
             "hold this long after the plan is done, then exit 0, s; 0: run on",
             Range::at_least(0));
    a->Visit(MINDSTEP_NVP(give_up_after_s),
             "exit 1 when not done after this robot time, s; 0: never", Range::at_least(0));
    a->Visit(MINDSTEP_NVP(start_timeout_s), "wait this long for the first state and the plan, s",
             Range::above(0));
    a->Visit(MINDSTEP_NVP(state_timeout_s),
             "robot-state stream lost after this long without a state, s (wall clock)",
             Range::above(0));
    a->Visit(MINDSTEP_NVP(summary_file),
             "run summary written at the end (working directory); empty: none");
    a->Visit("waypoint", &core.fsm.waypoint, "way-point of eq. 8-9");
    a->Visit("fsm", &core.fsm, "FSM transition thresholds");
    a->Visit("shaper", &core.shaper, "reference shaping");
    a->Visit("balance", &core.balance, "fall detection");
    a->Visit("qp", &core.qp, "whole-body QP weights and gains");
    a->Visit("upright_base", &core.upright_base,
             "track an upright base (the plan posture's yaw only)");
  }
};

/// Reads and checks the `controller:` section; errors name the file and key.
ControllerNodeConfig read_controller_node_config(common::ConfigNode& root);

/// Every key of the `controller:` section with its default and doc string (for --help).
std::string controller_node_config_keys();

/// The effective `controller:` section as YAML (what --print-config shows and the summary keeps).
YAML::Node dump_controller_node_config(const ControllerNodeConfig& config);

}  // namespace mindstep::controller
