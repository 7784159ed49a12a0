#include "climb/realtime_disturbance.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace mindstep::climb {

namespace {
void require_probability(double value, const char* field) {
  if (!(std::isfinite(value) && value >= 0.0 && value < 1.0)) {
    throw std::invalid_argument(std::string("real-time disturbance: ") + field + " = " +
                                std::to_string(value) + ", expected a probability in [0, 1)");
  }
}
}  // namespace

void RealTimeDisturbanceConfig::validate() const {
  require_probability(miss_rate, "miss_rate");
  require_probability(burst_rate, "burst_rate");
  if (burst_max_steps < 1) {
    throw std::invalid_argument("real-time disturbance: burst_max_steps = " +
                                std::to_string(burst_max_steps) + ", expected >= 1");
  }
}

RealTimeDisturbance::RealTimeDisturbance(const RealTimeDisturbanceConfig& config)
    : config_((config.validate(), config)), rng_(config.seed) {}

bool RealTimeDisturbance::answers() {
  const double miss = uniform_(rng_);
  const double burst = uniform_(rng_);
  if (burst_left_ == 0 && burst < config_.burst_rate) {
    std::uniform_int_distribution<int> length(1, config_.burst_max_steps);
    burst_left_ = length(rng_);
    ++bursts_;
  }
  if (burst_left_ > 0) {
    --burst_left_;
    ++missed_;
    return false;
  }
  if (miss < config_.miss_rate) {
    ++missed_;
    return false;
  }
  return true;
}

}  // namespace mindstep::climb
