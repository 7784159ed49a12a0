#pragma once
// The controller of paper §3 as one DDS-free object: each tick it turns the measured robot state
// (what the robot-state topic carries: floating-base state and the contact wrenches of the
// robot's surfaces) and the latest decoder command into joint torques, by
//   measurement → FSM (contact set, targets, way-point of eq. 8–9) → reference shaping →
//   whole-body QP → torques.
// The controller process wraps it; the closed-loop tests drive it against the plant in-process.
// It reads nothing of the plant but the state it is given: its dynamics model is its own
// SimbodyRobot built from the same robot description.

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "controller/balance_monitor.h"
#include "controller/fsm.h"
#include "controller/reference_shaper.h"
#include "controller/whole_body_qp.h"
#include "dynamics/floating_base_state.h"
#include "dynamics/simbody_robot.h"
#include "plan/contact_plan.h"
#include "robot/robot_model.h"
#include "robot/scene.h"

namespace mindstep::controller {

struct WholeBodyControllerConfig {
  FsmConfig fsm;
  ReferenceShaperConfig shaper;
  WholeBodyQpConfig qp;
  BalanceMonitorConfig balance;
  /// Track an upright base (the plan posture's yaw only) instead of the plan posture's full base
  /// orientation. A posture generator is free to tilt the pelvis by tens of degrees to satisfy
  /// its contacts; tracking that tilt swings the trunk through the transition, while the CoM and
  /// contact tasks do not need it.
  bool upright_base = true;
  /// The plan's first state must match the measured state: every initial contact surface within
  /// this distance (m) and angle (rad) of its planned placement.
  double start_position_tolerance = 0.03;
  double start_orientation_tolerance = 0.1;

  /// Throws std::invalid_argument naming the field and the value.
  void validate() const;
};

/// One tick's measurements. Size surface_force once with WholeBodyControllerInput(robot).
struct WholeBodyControllerInput {
  WholeBodyControllerInput() = default;
  explicit WholeBodyControllerInput(const robot::RobotModel& robot);

  double time = 0.0;  ///< s, the state's (robot) time, monotonic
  dynamics::FloatingBaseState state;
  /// Force the environment applies on each robot surface (RobotModel::surfaces order), world, N;
  /// zero for a surface not in contact.
  std::vector<Eigen::Vector3d> surface_force;
  bool has_command = false;  ///< a decoder command arrived since the last tick
  int command = 0;           ///< c_t ∈ {-1, 0, +1}
};

/// What one tick produced.
enum class ControllerStatus {
  kOk,            ///< torques from the QP
  kInvalidState,  ///< non-finite or wrongly sized state: the last valid torque is held
  kQpFailed,      ///< the QP failed: the last valid torque is held
};
const char* to_string(ControllerStatus status);

struct WholeBodyControllerOutput {
  ControllerStatus status = ControllerStatus::kOk;
  FsmOutput fsm;           ///< FSM status and the shaped targets the QP tracked
  WholeBodyQpOutput qp;    ///< torques (qp.torque), QP statistics and task errors
  double tick_time = 0.0;  ///< s, measurement + FSM + shaping + QP
  /// The run's first loss of balance (latched; BalanceReport::lost() false while balanced).
  BalanceReport balance;
};

class WholeBodyController {
 public:
  /// Validates config and plan against robot and scene (std::invalid_argument naming the field or
  /// plan state). Robot, scene and plan are copied.
  WholeBodyController(const plans::ContactPlan& plan, const robot::RobotModel& robot,
                      const robot::Scene& scene, const WholeBodyControllerConfig& config = {});
  ~WholeBodyController();
  WholeBodyController(const WholeBodyController&) = delete;
  WholeBodyController& operator=(const WholeBodyController&) = delete;

  /// Throws std::invalid_argument when `state` does not realize the plan's first contact state
  /// (names the surface, its distance and angle to the placement, and the tolerance), or is not
  /// finite or not sized for the robot.
  void check_initial_state(const dynamics::FloatingBaseState& state) const;

  /// An output sized for this controller (allocates; call once).
  WholeBodyControllerOutput make_output() const;

  /// One control tick. Never throws for bad measurements (reported in out.status, the torque is
  /// held); throws std::invalid_argument only when `in.surface_force` is not sized for the robot.
  /// No allocation.
  void update(const WholeBodyControllerInput& in, WholeBodyControllerOutput& out);

  /// Operator requests, honoured at the next tick (Fsm::request_*).
  void request_pause() { fsm_.request_pause(); }
  void request_resume() { fsm_.request_resume(); }
  void request_next_step() { fsm_.request_next_step(); }

  const Fsm& fsm() const { return fsm_; }
  const WholeBodyQp& qp() const { return *qp_; }
  const robot::RobotModel& robot() const { return robot_; }
  const WholeBodyControllerConfig& config() const { return config_; }

 private:
  robot::RobotModel robot_;
  robot::Scene scene_;
  WholeBodyControllerConfig config_;
  Fsm fsm_;
  ReferenceShaper shaper_;
  BalanceMonitor balance_;
  std::unique_ptr<WholeBodyQp> qp_;
  std::unique_ptr<dynamics::SimbodyRobot> measure_;  // forward kinematics of the measured state
  std::vector<int> surface_link_;                    // per robot surface: SimbodyRobot link index
  FsmInput fsm_in_;
  Eigen::VectorXd nu_;
  bool started_ = false;
  double last_time_ = 0.0;
};

}  // namespace mindstep::controller
