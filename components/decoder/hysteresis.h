#pragma once
// Three-valued command of the decoder, paper eq. 7:
//   c_t = +1 if P(k_t=+1) > P_thresh and c_{t-1} != +1,
//         -1 if P(k_t=-1) > P_thresh and c_{t-1} != -1,
//          0 otherwise.
// Taken literally, a sustained P(k=+1) > P_thresh gives +1, 0, +1, 0, ...: c_t is the rate of
// change of the way-point (eq. 9), so a held intention keeps moving it, at half the tick rate.

namespace mindstep::decoder {

struct HysteresisConfig {
  double p_thresh = 0.6;  ///< in [0.5, 1)
  /// Command sent for class k = +1 (the paper: imagined left arm -> +1, way-point up); class
  /// k = -1 sends the opposite. Must be +1 or -1.
  int plus_command = +1;
};

/// Throws std::invalid_argument naming the field.
void validate(const HysteresisConfig& config);

class Hysteresis {
 public:
  explicit Hysteresis(const HysteresisConfig& config = {});

  /// One step of eq. 7 from P(k_t = +1) and P(k_t = -1) (pass both: each is computed without
  /// cancellation from the logit). Returns the command in {-1, 0, +1} after the class-to-command
  /// mapping. Called at 128 Hz; no allocation.
  int update(double p_plus, double p_minus);

  /// Forces c_{t-1} = 0 (after rejected input), so the next step starts from "no command".
  void force_zero() { previous_class_ = 0; }
  void reset() { previous_class_ = 0; }

  /// The last command after mapping (0 before the first step).
  int previous_command() const { return previous_class_ * config_.plus_command; }
  const HysteresisConfig& config() const { return config_; }

 private:
  HysteresisConfig config_;
  int previous_class_ = 0;  // c_{t-1} in class terms (k = +1 -> +1)
};

}  // namespace mindstep::decoder
