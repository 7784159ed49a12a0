#pragma once
// Tells, every tick, whether the robot has lost its balance, from the measured state alone: the
// base tipped, the CoM sunk below any posture of the plan, or a contact of the constraint set
// slid or lifted far off its placement. A controller that only notices a fall when the plant
// stops answering ("robot state stream lost", 5 s later) tells the user nothing; this names the
// state, the phase and the link at the tick it happens. No allocation.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "controller/fsm.h"
#include "plan/contact_plan.h"
#include "robot/robot_model.h"

namespace mindstep::controller {

struct BalanceMonitorConfig {
  /// The base's z axis more than this from vertical, rad.
  double max_tilt = 0.6;
  /// The CoM more than this below the lowest CoM of the plan's postures, m.
  double max_com_drop = 0.15;
  /// An active contact's surface more than this from its planned placement, m.
  double max_contact_offset = 0.10;

  /// Throws std::invalid_argument naming the field and the value.
  void validate() const;
};

enum class BalanceLoss {
  None,
  BaseTilted,      ///< value: tilt, rad
  ComDropped,      ///< value: m below the plan's lowest CoM
  ContactSlipped,  ///< value: m from its placement; surface: the robot surface
};
const char* to_string(BalanceLoss loss);

/// The first loss of balance of a run (latched: the report describes how it began).
struct BalanceReport {
  BalanceLoss loss = BalanceLoss::None;
  double value = 0.0;
  int surface = -1;      ///< robot surface (ContactSlipped), else -1
  double time = 0.0;     ///< s
  int target_state = 0;  ///< FSM state then
  FsmPhase phase = FsmPhase::Done;
  bool lost() const { return loss != BalanceLoss::None; }
};

/// The report in words, naming how, when, the plan state, the phase and the link (`robot`'s
/// surface names); "" while balanced. Allocates: for logs and summaries, not the 1-kHz path.
std::string describe(const BalanceReport& report, const robot::RobotModel& robot);

class BalanceMonitor {
 public:
  /// Throws std::invalid_argument for a bad config.
  BalanceMonitor(const plans::ContactPlan& plan, const BalanceMonitorConfig& config = {});

  /// Checks the measured state of this tick against the FSM's contact set; latches the first
  /// loss into report().
  void check(const FsmInput& in, const Eigen::Vector3d& base_up, const FsmOutput& fsm);

  const BalanceReport& report() const { return report_; }

 private:
  BalanceMonitorConfig config_;
  double lowest_com_ = 0.0;
  BalanceReport report_;
};

}  // namespace mindstep::controller
