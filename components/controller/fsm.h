#pragma once
// The controller's finite-state machine (paper §3 and §5): it walks a contact plan transition by
// transition, "Shift CoM" for a removing transition and "Move contact link" (sub-states "to
// way-point" and "to goal", switched at the way-point's threshold plane) for an adding one, and
// decides from measured contact forces and link motion when a contact leaves or joins the
// constraint set. It tells the QP which contacts are active and what to track; it computes no
// torques. Operator pause / next step and stall detection (Figure 9) are part of it. "Stalled" is
// a flag over the "Move contact link" sub-states rather than a phase of its own, because the
// brain command must keep acting on the way-point to free the link.

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "controller/waypoint.h"
#include "plan/contact_plan.h"
#include "robot/robot_model.h"
#include "robot/scene.h"

namespace mindstep::controller {

struct FsmConfig {
  /// "Shift CoM" ends when the normal force on the contact to remove stays below this, N ...
  double release_force = 5.0;
  /// ... with the measured CoM within this distance of the next posture's CoM, m. The QP may
  /// unload a contact transiently while it accelerates the CoM (the force distribution of a
  /// double support is not unique); only an unloaded contact under a CoM that has arrived means
  /// the remaining contacts carry the robot.
  double release_com_distance = 0.02;
  /// ... and with the measured capture point (ξ = c + ċ/ω, ω = √(g/h), h the CoM height over
  /// the remaining contacts) at least release_support_margin (m) inside the support polygon of
  /// the contacts that remain. Until it is, the contact keeps the share of the weight that holds
  /// the capture point there: the bound on its normal force is at least
  /// (release_support_margin − d) / l of the weight (d: the capture point's signed distance
  /// inside the polygon; l: the contact's horizontal distance from the capture point, the lever
  /// of a moment balance about the polygon's edge). The CoM reference's progress
  /// alone unloaded the trailing foot while the measured CoM still lagged behind the front
  /// foot's heel: under 1 % missed plant steps the robot tipped back over it (5 of 24 real-time
  /// emulations). Applies when every remaining contact faces up (normal within ~45° of vertical);
  /// a wall or rail side contact makes the ground polygon meaningless, and no guard is applied.
  double release_support_margin = 0.02;
  /// The CoM target (the next posture's CoM) is moved horizontally, when needed, to lie at least
  /// this far (m, >= release_support_margin) inside the support polygon of the contacts that
  /// carry the robot through the transition, measured where they are at each tick. A foot set
  /// down off its placement (up to 3 touchdown_radius along the surface), or one that slips and
  /// turns as the weight comes onto it, leaves the plan's CoM near the edge of the actual
  /// support: measured, 2.8 cm of slip and 0.06 rad of turn after landing left it 1.6 cm inside
  /// the heel, where the release guard would have waited forever.
  double com_support_margin = 0.03;
  /// "Move contact link" ends when the normal force on the moving surface stays above this, N ...
  double contact_force = 20.0;
  /// ... while the moving surface's speed stays below this, m/s ...
  double contact_speed = 0.02;
  /// ... and the surface lies on its planned placement: its origin within placement_distance (m)
  /// of the placement along the scene surface and placement_height (m) of it along the normal,
  /// its normal within placement_tilt (rad) of the placement's. Force and speed alone let the
  /// Figure 9 run declare the step done with the sole resting tilted on the kerb, 7.6 cm short
  /// of its placement and 7 cm above the tread. The distance allows a foot set down up to
  /// 3 touchdown_radius off and its slip as the weight comes onto it (2-3 cm measured).
  double placement_distance = 0.05;
  double placement_height = 0.02;
  double placement_tilt = 0.1;
  /// Touching down, "to goal" first aims this far beneath the goal surface, m (the press of
  /// touchdown_press_rate starts from here): a target exactly on the surface would bring the
  /// link to rest touching it with no force, and the contact would never count as established.
  double touchdown_depth = 0.03;
  /// ... but only while the link is within touchdown_radius (m, along the goal surface) of its
  /// goal, or touches the surface (normal force above release_force) within 3 touchdown_radius of
  /// it, or has stalled (stall_*) within 3 touchdown_radius of it; otherwise "to goal" aims
  /// touchdown_clearance (m) above the goal. The tracking lag along a
  /// path that meets the surface at a grazing angle would otherwise set the link down short of
  /// its placement, where friction then holds it.
  double touchdown_radius = 0.01;
  double touchdown_clearance = 0.03;
  /// While touching down and touching (normal force above release_force) but loaded below
  /// contact_force, the target sinks further beneath the surface at this rate (m/s), down to
  /// touchdown_max_depth (m) beneath it: the press force grows until the contact carries
  /// contact_force. Without it a foot set down at a few N never reached the contact threshold,
  /// or was added at ~30 N and slipped and spun when the weight came onto it.
  double touchdown_press_rate = 0.05;
  double touchdown_max_depth = 0.15;
  /// How long a release / contact condition must hold before it counts, s (0: one tick).
  double confirm_time = 0.01;
  /// Stall: the moving surface, farther than stall_distance (m) from its current target, has
  /// not come closer to it by stall_speed x stall_time over the last stall_time (s): its mean
  /// approach speed is below stall_speed (m/s). Approach, not speed: a foot held against a
  /// collision constraint still creeps and rocks at a few mm/s (the sole frame swings with the
  /// foot's pitch), which flickered a speed test on and off; it makes no progress. A stall holds
  /// until the link gains that distance on the target again, or the target moves (a command).
  double stall_speed = 0.005;
  double stall_time = 1.0;
  double stall_distance = 0.02;
  /// The paper's brain-controlled phase (§5, Figure 5's highlighted transition): the adding
  /// transition that reaches this plan state (-1: none) holds its moving link at the way-point
  /// the user steers — the threshold plane does not switch it to touch-down — until the
  /// operator's "next step", which starts the touch-down (not the forced end of the transition
  /// it is elsewhere) ...
  int operator_state = -1;
  /// ... or, as the paper's operator did after ~300 s, once the link has been moving for this
  /// long, s (0: only the operator's command).
  double operator_after_s = 0.0;
  WaypointConfig waypoint;

  /// Throws std::invalid_argument naming the field and the value.
  void validate() const;
};

enum class FsmPhase {
  ShiftCom,        ///< removing transition: track the next CoM until the contact unloads
  MoveToWaypoint,  ///< adding transition, lift-off: track the way-point
  MoveToGoal,      ///< adding transition, touch-down: track the planned placement
  /// The last plan state is reached: every contact of it lies on its placement (placement_*),
  /// carries more than release_force and moves slower than contact_speed.
  Done,
};
const char* fsm_phase_name(FsmPhase phase);

/// Why a decoder command did not move the way-point.
enum class CommandResult {
  None,       ///< no command this tick
  Applied,    ///< moved the way-point (possibly clipped: see Fsm output waypoint_status)
  NotMoving,  ///< ignored: the FSM is not in "Move contact link"
  Paused,     ///< ignored: the operator paused the FSM
  Invalid,    ///< ignored: c_t not in {-1, 0, +1}
};
const char* command_result_name(CommandResult result);

/// Measurements of one tick. Vectors are indexed like RobotModel::surfaces (every surface, so the
/// link that starts moving in this very tick is measured too: forward kinematics of the measured
/// state); size them once with FsmInput(robot) and refill in place.
struct FsmInput {
  FsmInput() = default;
  explicit FsmInput(const robot::RobotModel& robot);

  double time = 0.0;             ///< s, monotonic (the robot state's time)
  Eigen::VectorXd normal_force;  ///< N, measured normal contact force per robot surface
  std::vector<Eigen::Vector3d> surface_position;  ///< world, m, origin of each robot surface
  std::vector<Eigen::Vector3d> surface_velocity;  ///< world, m/s, of the same points
  /// world, orientation of each robot surface frame (its z axis the outward normal)
  std::vector<Eigen::Matrix3d> surface_rotation;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();           ///< measured CoM, world, m
  Eigen::Vector3d com_velocity = Eigen::Vector3d::Zero();  ///< measured CoM velocity, world, m/s
  bool has_command = false;  ///< a new decoder command arrived since the last tick
  int command = 0;           ///< c_t ∈ {-1, 0, +1} (eq. 7), valid when has_command
};

/// An active contact: robot surface index (RobotModel::surfaces), scene surface index
/// (Scene::surfaces) and the planned world pose of the robot surface frame.
struct ActiveContact {
  int robot_surface = -1;
  int scene_surface = -1;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
};

/// What the QP must do this tick, and the FSM's status (for the controller status topic).
struct FsmOutput {
  FsmPhase phase = FsmPhase::ShiftCom;
  bool paused = false;
  bool stalled = false;
  /// Plan state being reached (1 .. n-1; n-1 when Done).
  int target_state = 0;
  std::vector<ActiveContact> active_contacts;  ///< the constraint set (capacity preallocated)

  Eigen::Vector3d com_target = Eigen::Vector3d::Zero();  ///< world, m
  /// Feed-forward velocity of com_target, m/s: zero from the FSM (its targets are steps); the
  /// ReferenceShaper fills it when it smooths the target.
  Eigen::Vector3d com_velocity = Eigen::Vector3d::Zero();
  Eigen::Isometry3d posture_base_target = Eigen::Isometry3d::Identity();
  Eigen::VectorXd posture_joint_target;  ///< rad, actuated order

  /// "Shift CoM": the robot surface whose contact is being removed (-1 otherwise), and the upper
  /// bound on its normal force as a fraction of the robot's weight (1 from the FSM; the
  /// ReferenceShaper lowers it to 0 as the CoM reference reaches its target, so that the QP
  /// unloads the contact instead of spreading the weight over every contact it is given).
  int releasing_surface = -1;
  double release_load_fraction = 1.0;
  /// "Shift CoM": the least release_load_fraction may be lowered to (FsmConfig
  /// release_support_margin: the share of the weight the contact must keep while the capture
  /// point is not yet inside the remaining support), and that signed distance, m (+infinity when
  /// no guard applies; 0 outside "Shift CoM").
  double release_load_floor = 0.0;
  double support_distance = 0.0;

  /// Robot surface index of the moving link, -1 outside "Move contact link"; the moving_* and
  /// way-point fields below are meaningful only when it is >= 0.
  int moving_surface = -1;
  Eigen::Vector3d moving_position = Eigen::Vector3d::Zero();         ///< measured, world, m
  Eigen::Vector3d moving_target_position = Eigen::Vector3d::Zero();  ///< world, m
  Eigen::Quaterniond moving_target_orientation = Eigen::Quaterniond::Identity();  ///< -> world
  /// Feed-forward velocity of moving_target_position, m/s (zero from the FSM, see com_velocity).
  Eigen::Vector3d moving_target_velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d moving_goal_position = Eigen::Vector3d::Zero();  ///< P_g, world, m
  int moving_scene_surface = -1;  ///< scene surface (Scene::surfaces index) of the goal placement
  double moving_distance = 0.0;   ///< m, moving surface to its current target
  /// m, moving surface to the point the stall test measures progress towards: the way-point,
  /// or in "to goal" the goal placement itself (not the aim above or beneath it).
  double stall_distance = 0.0;

  Eigen::Vector3d waypoint = Eigen::Vector3d::Zero();  ///< P_w, world, m
  Eigen::Vector3d threshold_point = Eigen::Vector3d::Zero();
  Eigen::Vector3d threshold_normal = Eigen::Vector3d::UnitX();
  double waypoint_height = 0.0;  ///< m along v

  double com_error = 0.0;  ///< m, |measured CoM - target|

  // Events of this tick.
  CommandResult command = CommandResult::None;
  WaypointStatus waypoint_status;  ///< of the command applied this tick
  int contact_removed = -1;        ///< robot surface that left the constraint set this tick
  int contact_added = -1;          ///< robot surface that joined it this tick
  bool threshold_crossed = false;  ///< switched to "to goal" this tick
  bool stall_detected = false;     ///< became stalled this tick
  bool forced = false;  ///< a transition (or the held touch-down) was forced by "next step"
  /// The moving link is held at the way-point for the operator (FsmConfig::operator_state).
  bool held_for_operator = false;
  /// The last transition's own condition holds, but this contact of the final state (robot
  /// surface index) is not established, so the plan is not Done; -1 otherwise.
  int unestablished_surface = -1;
};

class Fsm {
 public:
  /// Validates `config` and the plan against robot and scene (throws std::invalid_argument naming
  /// the field), precomputes every state's contacts, and starts at the first transition (Done
  /// right away for a plan with a single state). The robot, scene and plan are copied from.
  Fsm(const plans::ContactPlan& plan, const robot::RobotModel& robot, const robot::Scene& scene,
      const FsmConfig& config = {});

  /// One control tick (200 Hz - 1 kHz): consumes measurements and operator requests, takes at most
  /// one transition, and fills `out` (made by make_output()). No allocation. Throws
  /// std::invalid_argument when `in` is not sized for the robot (both sizes in the message).
  void tick(const FsmInput& in, FsmOutput& out);

  /// An output sized for this FSM (allocates; call once).
  FsmOutput make_output() const;

  /// Operator commands, honoured at the next tick. Pause holds the current transition (no
  /// transition is taken, the moving link holds where it is, decoder commands are ignored);
  /// resume continues; next_step completes the current transition even when its condition is
  /// not met (the paper's "next step" after its 300-s controlled phase), paused or not.
  void request_pause() { pause_request_ = true; }
  void request_resume() { resume_request_ = true; }
  void request_next_step() { next_step_request_ = true; }

  FsmPhase phase() const { return phase_; }
  int target_state() const { return static_cast<int>(k_); }
  bool paused() const { return paused_; }
  bool stalled() const { return stalled_; }
  const Waypoint& waypoint() const { return waypoint_; }
  const plans::ContactPlan& plan() const { return plan_; }
  std::size_t num_surfaces() const { return n_surfaces_; }

 private:
  struct StateContacts {
    std::vector<ActiveContact> contacts;
  };
  void begin_transition(const FsmInput& in);
  void finish_transition(const FsmInput& in, FsmOutput& out);
  void fill_output(const FsmInput& in, FsmOutput& out) const;
  // The steps of tick(), in its order.
  /// Throws std::invalid_argument when `in` is not sized for the robot.
  void check_input_sizes(const FsmInput& in) const;
  /// com_target_ and support_distance_ for the transition in progress.
  void update_support_measures(const FsmInput& in);
  /// Operator pause and resume; `m` is the moving surface (-1 when none).
  void take_pause_requests(const FsmInput& in, int m);
  /// A decoder command: applied to the way-point while a link moves, or why not.
  void take_command(const FsmInput& in, bool moving, FsmOutput& out);
  /// "Shift CoM": whether the contact to remove is unloaded (this tick).
  bool shift_com_complete(const FsmInput& in) const;
  /// "Move contact link" on surface m: the threshold-plane switch to "to goal", the touch-down
  /// aim and the stall test; returns whether the contact is established (this tick).
  bool move_contact_link(const FsmInput& in, int m, double dt, FsmOutput& out);
  /// "To goal": whether to aim beneath the goal surface, and how far (touching_down_, settle_,
  /// press_depth_).
  void update_touchdown(const FsmInput& in, int m, double dt);
  /// The stall window of the moving link at `p` (stalled_, out.stall_detected).
  void update_stall(const FsmInput& in, const Eigen::Vector3d& p, FsmOutput& out);
  /// Whether robot surface s lies on `placement` (FsmConfig placement_*), as measured.
  bool on_placement(const FsmInput& in, int s, const Eigen::Isometry3d& placement) const;
  /// Whether every contact of plan state k lies on its placement, carries more than
  /// release_force and moves slower than contact_speed; else the first that does not, in
  /// `surface` (robot surface index).
  bool contacts_established(const FsmInput& in, std::size_t k, int& surface) const;
  /// Finishes the transition once its completion condition has held for confirm_time.
  void confirm_completion(bool condition, const FsmInput& in, FsmOutput& out);
  int robot_surface_index(const std::string& name) const;
  /// Signed distance of the measured capture point inside the support polygon of plan state k's
  /// contacts (FsmConfig::release_support_margin), m; +infinity when a contact does not face up.
  double capture_point_margin(const FsmInput& in, std::size_t k);
  /// Builds in hull_ the ground support polygon of plan state k's contacts where they are
  /// measured; returns its vertex count and their mean height (m) in `height`, or 0 when a
  /// contact does not face up.
  std::size_t support_hull(const FsmInput& in, std::size_t k, double& height);
  /// plan_.states[k_].com moved horizontally com_support_margin inside the support of plan
  /// state `support` (unchanged when it already is, or when no polygon applies).
  Eigen::Vector3d supported_com(const FsmInput& in, std::size_t support);
  /// What a moving link's stall is judged by: the way-point, or in "to goal" the goal placement
  /// itself (not the aim above or beneath it).
  Eigen::Vector3d stall_target() const;
  /// The current transition waits at the way-point for the operator (operator_state).
  bool held_for_operator() const;
  /// "to way-point" -> "to goal" (threshold crossed, or the operator's next step).
  void start_touchdown(FsmOutput& out);
  /// com_target_ for the current transition (supported_com on its carrying contacts).
  void update_com_target(const FsmInput& in);

  plans::ContactPlan plan_;
  FsmConfig config_;
  std::vector<std::string> robot_surfaces_;
  std::size_t n_surfaces_ = 0;
  std::size_t max_contacts_ = 0;
  std::vector<StateContacts> state_contacts_;    // per plan state
  std::vector<int> moved_index_;                 // per plan state: robot surface index or -1
  std::vector<Eigen::Isometry3d> moved_goal_;    // per plan state: placement pose of the moved one
  std::vector<Eigen::Vector3d> moved_normal_;    // per plan state: scene surface normal (world)
  std::vector<Eigen::Vector3d> moved_x_;         // per plan state: scene surface x axis (world)
  std::vector<int> moved_scene_;                 // per plan state: scene surface of the moved one
  std::vector<Eigen::Vector2d> surface_half_;    // per robot surface: rectangle half sizes, m
  std::vector<Eigen::Vector2d> corners_, hull_;  // support polygon workspace (4 per contact)
  double support_distance_ = 0.0;  // m, capture_point_margin of the current "Shift CoM"
  Eigen::Vector2d capture_point_ = Eigen::Vector2d::Zero();  // world xy, m, of the same tick
  Eigen::Vector3d com_target_ = Eigen::Vector3d::Zero();     // update_com_target

  Waypoint waypoint_;
  std::size_t k_ = 0;  // plan state being reached
  FsmPhase phase_ = FsmPhase::Done;
  bool started_ = false;          // the current transition's start has been latched
  bool touching_down_ = false;    // "to goal" aims beneath the goal surface (this tick)
  bool settle_ = false;           // stalled near the goal: set down where it is
  double press_depth_ = 0.0;      // m, how far beneath it
  double last_tick_time_ = -1.0;  // s, time of the previous tick (-1: none yet)
  double move_start_ = 0.0;       // s, when the current "Move contact link" began
  bool paused_ = false;
  bool stalled_ = false;
  bool pause_request_ = false, resume_request_ = false, next_step_request_ = false;
  double condition_since_ = -1.0;  // s, when the completion condition started to hold (-1: not)
  // Stall window: when (s; -1: not started) and how far from its target (m) the moving link
  // last made progress.
  double progress_since_ = -1.0;
  double progress_distance_ = 0.0;
  Eigen::Vector3d hold_position_ = Eigen::Vector3d::Zero();  // moving link target while paused
};

}  // namespace mindstep::controller
