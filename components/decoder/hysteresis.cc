#include "decoder/hysteresis.h"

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
}

Hysteresis::Hysteresis(const HysteresisConfig& config) : config_(config) { validate(config_); }

int Hysteresis::update(double p_plus, double p_minus) {
  int c = 0;
  if (p_plus > config_.p_thresh && previous_class_ != +1) {
    c = +1;
  } else if (p_minus > config_.p_thresh && previous_class_ != -1) {
    c = -1;
  }
  previous_class_ = c;
  return c * config_.plus_command;
}

}  // namespace mindstep::decoder
