#pragma once
// Three-valued command of the decoder, paper eq. 7:
//   c_t = +1 if P(k_t=+1) > P_thresh and c_{t-1} != +1,
//         -1 if P(k_t=-1) > P_thresh and c_{t-1} != -1,
//          0 otherwise.
// Taken literally, a sustained P(k=+1) > P_thresh gives +1, 0, +1, 0, ...: c_t is the rate of
// change of the way-point (eq. 9), so a held intention keeps moving it, at half the tick rate
// (~64 commands/s at 128 Hz; with a 5-mm way-point step that is metres in a few seconds). Two
// optional rules lower that rate; both default off, so the default is the literal eq. 7:
//  - refractory_s: after a command of one sign, no command of that sign for refractory_s;
//  - rearm: after a command of class k, the next one of class k only once P(k) has been at or
//    below P_thresh since (one command per excursion of P(k) above the threshold).
//  - dwell_s: a command of class k only once P(k) has stayed above P_thresh for dwell_s (the
//    Graz BCI's "dwell time": a classifier trained on left against right imagery is
//    overconfident on rest, where its probability swings across the threshold for fractions of
//    a second; a user's imagery holds it there for seconds).
// Each rule applies per sign: a +1 never delays a -1.

#include <cstdint>

namespace mindstep::decoder {

struct HysteresisConfig {
  double p_thresh = 0.6;  ///< in [0.5, 1)
  /// Command sent for class k = +1 (the paper: imagined left arm -> +1, way-point up); class
  /// k = -1 sends the opposite. Must be +1 or -1.
  int plus_command = +1;
  /// After a command of one sign, none of the same sign for this long (s, >= 0); 0: eq. 7.
  double refractory_s = 0.0;
  /// After a command of class k, the next command of class k only once P(k) has fallen to
  /// P_thresh or below since.
  bool rearm = false;
  /// P(k) must have stayed above P_thresh this long before a command of class k (s, >= 0; 0: eq.
  /// 7, the step itself).
  double dwell_s = 0.0;
  /// Rate at which update() is called (the decoder's 128-Hz grid; the online decoder sets it
  /// from the model); turns refractory_s into steps.
  double step_rate_hz = 128.0;
};

/// Throws std::invalid_argument naming the field (hysteresis.<field>), its value and what was
/// expected.
void validate(const HysteresisConfig& config);

class Hysteresis {
 public:
  explicit Hysteresis(const HysteresisConfig& config = {});

  /// One step of eq. 7 from P(k_t = +1) and P(k_t = -1) (pass both: each is computed without
  /// cancellation from the logit), with the refractory and re-arm rules when enabled. Returns the
  /// command in {-1, 0, +1} after the class-to-command mapping. Called at step_rate_hz; no
  /// allocation.
  int update(double p_plus, double p_minus);

  /// Forces c_{t-1} = 0 (after rejected input), so the next step starts from "no command". The
  /// refractory and re-arm state is kept: rejected input is no evidence that the user let go.
  void force_zero() { previous_class_ = 0; }
  /// `steps` steps passed without update() (outputs of a rejected chunk): they count towards the
  /// refractory time.
  void skip(std::int64_t steps);
  /// Back to the state after construction.
  void reset();

  /// The last command after mapping (0 before the first step).
  int previous_command() const { return previous_class_ * config_.plus_command; }
  const HysteresisConfig& config() const { return config_; }
  /// refractory_s in steps: a command of the same sign needs at least this many steps after the
  /// last one (1 when refractory_s = 0, which eq. 7's c_{t-1} rule already implies).
  std::int64_t refractory_steps() const { return refractory_steps_; }

 private:
  // Per class (index 0: k = +1, 1: k = -1).
  struct ClassState {
    std::int64_t steps_since_command = -1;  // -1: no command yet
    std::int64_t steps_above = 0;           // consecutive steps with P(k) > P_thresh
    bool armed = true;
  };
  bool allowed(const ClassState& s, int cls) const;
  void advance(std::int64_t steps);

  HysteresisConfig config_;
  std::int64_t refractory_steps_ = 1;
  std::int64_t dwell_steps_ = 0;
  int previous_class_ = 0;  // c_{t-1} in class terms (k = +1 -> +1)
  ClassState state_[2];
};

}  // namespace mindstep::decoder
