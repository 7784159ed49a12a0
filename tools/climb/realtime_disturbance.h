#pragma once
// Emulates, in lockstep, what a real-time deployment does to the controller: the plant steps at
// 1 kHz whatever happens, and holds its last torque for every step whose answer is late. Two
// kinds of lateness are drawn, seeded: single missed steps (a tick that overran its 1 ms), and
// bursts of consecutive misses (the controller process descheduled for a few ms on a busy
// machine). After a miss the controller ticks on the newest state, as its one-slot inbox does.
// Deterministic for a seed: a seed that falls falls again, and can be debugged.

#include <cstdint>
#include <random>

namespace mindstep::climb {

struct RealTimeDisturbanceConfig {
  /// Probability that one step's answer is missed, independently per step.
  double miss_rate = 0.0;
  /// Probability per step that a burst of misses starts ...
  double burst_rate = 0.0;
  /// ... lasting a uniformly drawn 1 .. burst_max_steps steps (1 ms each).
  int burst_max_steps = 15;
  std::uint64_t seed = 1;

  /// Throws std::invalid_argument naming the field and the value.
  void validate() const;
  bool active() const { return miss_rate > 0.0 || burst_rate > 0.0; }
};

class RealTimeDisturbance {
 public:
  explicit RealTimeDisturbance(const RealTimeDisturbanceConfig& config);

  /// Whether the controller's answer reaches the plant for the next step (false: the plant holds
  /// the last torque). Call once per plant step.
  bool answers();

  int missed() const { return missed_; }
  int bursts() const { return bursts_; }

 private:
  RealTimeDisturbanceConfig config_;
  std::mt19937_64 rng_;
  std::uniform_real_distribution<double> uniform_{0.0, 1.0};
  int burst_left_ = 0;
  int missed_ = 0;
  int bursts_ = 0;
};

}  // namespace mindstep::climb
