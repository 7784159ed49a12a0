#include "decoder/hysteresis.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace mindstep::decoder {

void validate(const HysteresisConfig& c) {
  if (!(c.p_thresh >= 0.5 && c.p_thresh < 1.0)) {
    // Below 0.5 both branches of eq. 7 could hold at once.
    throw std::invalid_argument("hysteresis.p_thresh must be in [0.5, 1), got " +
                                std::to_string(c.p_thresh));
  }
  if (c.plus_command != 1 && c.plus_command != -1) {
    throw std::invalid_argument("hysteresis.plus_command must be +1 or -1, got " +
                                std::to_string(c.plus_command));
  }
  if (!(std::isfinite(c.refractory_s) && c.refractory_s >= 0.0)) {
    throw std::invalid_argument("hysteresis.refractory_s must be a finite number >= 0 (s), got " +
                                std::to_string(c.refractory_s));
  }
  if (!(std::isfinite(c.step_rate_hz) && c.step_rate_hz > 0.0)) {
    throw std::invalid_argument("hysteresis.step_rate_hz must be a finite number > 0 (Hz), got " +
                                std::to_string(c.step_rate_hz));
  }
  if (!(std::isfinite(c.dwell_s) && c.dwell_s >= 0.0 && c.dwell_s <= 60.0)) {
    throw std::invalid_argument("hysteresis.dwell_s must be a number in [0, 60] (s), got " +
                                std::to_string(c.dwell_s));
  }
  // An hour at the step rate: beyond it the refractory would never end in a session, which is
  // a mistake in the unit rather than a setting.
  if (c.refractory_s > 3600.0) {
    throw std::invalid_argument("hysteresis.refractory_s must be <= 3600 s, got " +
                                std::to_string(c.refractory_s));
  }
}

Hysteresis::Hysteresis(const HysteresisConfig& config) : config_(config) {
  validate(config_);
  // A step lands on the grid: "no command for refractory_s" allows the next one at the first
  // step at least refractory_s after the last (the tolerance keeps 0.25 s x 128 Hz at 32).
  const double steps = std::ceil(config_.refractory_s * config_.step_rate_hz - 1e-9);
  refractory_steps_ = std::max<std::int64_t>(1, static_cast<std::int64_t>(steps));
  // The step that crosses counts as the first above: dwell 0 sends on it, as eq. 7 does.
  dwell_steps_ =
      static_cast<std::int64_t>(std::ceil(config_.dwell_s * config_.step_rate_hz - 1e-9));
}

bool Hysteresis::allowed(const ClassState& s, int cls) const {
  if (previous_class_ == cls) return false;  // eq. 7: c_{t-1} != k
  if (!s.armed) return false;
  if (s.steps_above < dwell_steps_) return false;
  return s.steps_since_command < 0 || s.steps_since_command >= refractory_steps_;
}

void Hysteresis::advance(std::int64_t steps) {
  for (auto& s : state_) {
    if (s.steps_since_command >= 0) s.steps_since_command += steps;
  }
}

int Hysteresis::update(double p_plus, double p_minus) {
  advance(1);
  // Re-arming looks at this step's probability before the decision: P(k) <= P_thresh now
  // re-arms class k, and a P(k) above it at a later step may send again.
  if (config_.rearm) {
    if (!(p_plus > config_.p_thresh)) state_[0].armed = true;
    if (!(p_minus > config_.p_thresh)) state_[1].armed = true;
  }
  state_[0].steps_above = p_plus > config_.p_thresh ? state_[0].steps_above + 1 : 0;
  state_[1].steps_above = p_minus > config_.p_thresh ? state_[1].steps_above + 1 : 0;
  int c = 0;
  if (p_plus > config_.p_thresh && allowed(state_[0], +1)) {
    c = +1;
  } else if (p_minus > config_.p_thresh && allowed(state_[1], -1)) {
    c = -1;
  }
  if (c != 0) {
    ClassState& s = state_[c > 0 ? 0 : 1];
    s.steps_since_command = 0;
    if (config_.rearm) s.armed = false;
  }
  previous_class_ = c;
  return c * config_.plus_command;
}

void Hysteresis::skip(std::int64_t steps) {
  if (steps <= 0) return;
  advance(steps);
  // A dwell needs P(k) seen above the threshold throughout: rejected input breaks it.
  state_[0].steps_above = state_[1].steps_above = 0;
}

void Hysteresis::reset() {
  previous_class_ = 0;
  state_[0] = ClassState{};
  state_[1] = ClassState{};
}

}  // namespace mindstep::decoder
