#pragma once
// A schedule of decoder commands c_t ∈ {-1, 0, +1} (eq. 7) that stands in for a BMI user: the
// "scripted decoder output" that stands in for a BMI user and the decoder. Rules fire on what the
// controller reports (robot time, FSM state) and queue commands; tick() hands out one queued
// command per decoder tick (128 Hz), as the real decoder emits at most one c_t per tick. Free of
// DDS: the node maps ControllerStatus samples onto ControllerReport and publishes what tick()
// returns.

#include <cstddef>
#include <cstdint>
#include <deque>
#include <optional>
#include <vector>

namespace mindstep::scripted_decoder {

/// What fires a rule.
enum class Trigger {
  kAtTime,   ///< once, at the first report with robot time >= at_s
  kOnStall,  ///< at each rising edge of "stalled" (a new stall report)
  kOnMove,   ///< at the start of each "Move contact link" (its "to way-point" sub-state begins)
};

/// One rule: when `trigger` fires, queue `count` commands of value `command`, one per tick.
struct CommandRule {
  Trigger trigger = Trigger::kOnStall;
  double at_s = 0.0;  ///< robot time, s (kAtTime only)
  int command = 0;    ///< c_t ∈ {-1, 0, +1}; 0 queues a pause (ticks without a command)
  int count = 1;      ///< >= 1
};

/// Throws std::invalid_argument naming the rule and field ("rules[2].count: -3: expected >= 1").
void validate(const std::vector<CommandRule>& rules);

/// The controller's FSM state as the script sees it (mirrors msg::FsmState, without DDS).
enum class ControllerFsm { kIdle, kShiftCom, kMoveToWaypoint, kMoveToGoal, kHold, kDone, kStalled };

/// One controller status report.
struct ControllerReport {
  double robot_time_s = 0.0;
  ControllerFsm fsm = ControllerFsm::kIdle;
  std::uint32_t plan_state = 0;  ///< target state of the current transition
};

/// A rule that fired: what it queued, for logs.
struct Burst {
  std::size_t rule = 0;  ///< index in the rule list
  Trigger trigger = Trigger::kOnStall;
  int command = 0;
  int count = 0;
  double robot_time_s = 0.0;  ///< of the report that fired it
};

const char* trigger_name(Trigger trigger);

class CommandScript {
 public:
  /// Validates the rules (std::invalid_argument, see validate()).
  explicit CommandScript(std::vector<CommandRule> rules);

  /// Feeds one report, in arrival order; every report should be fed, not only the latest, so
  /// that a short stall between two decoder ticks is not missed. Rules that fire on the same
  /// report queue in rule order, after whatever is already queued. Returns the bursts fired.
  std::vector<Burst> observe(const ControllerReport& report);

  /// One decoder tick: the next queued command, 0 when the queue is empty. Constant time; it
  /// allocates nothing.
  int tick();

  /// Commands (including queued zeros) not yet handed out.
  std::size_t pending() const;
  /// Whether any report so far said the plan is done.
  bool done_reported() const { return done_reported_; }
  const std::vector<CommandRule>& rules() const { return rules_; }

 private:
  struct Segment {
    int command;
    int remaining;
  };

  std::vector<CommandRule> rules_;
  std::vector<bool> at_time_fired_;
  std::deque<Segment> queue_;  // runs of equal commands, so a large count costs one entry
  std::optional<ControllerFsm> last_fsm_;
  std::optional<std::uint32_t> last_move_plan_state_;
  bool done_reported_ = false;
};

}  // namespace mindstep::scripted_decoder
