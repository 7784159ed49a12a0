#include "controller/damper_parameters.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace mindstep::controller {

void validate_damper_parameters(const char* config, double influence_distance,
                                double safety_distance, double gain, double max_acceleration) {
  const auto require = [config](bool ok, const char* field, double value, const char* expected) {
    if (!ok) {
      throw std::invalid_argument(std::string(config) + "." + field + " = " +
                                  std::to_string(value) + ": expected " + expected);
    }
  };
  require(std::isfinite(safety_distance) && safety_distance >= 0.0, "safety_distance",
          safety_distance, ">= 0 m");
  require(std::isfinite(influence_distance) && influence_distance > safety_distance,
          "influence_distance", influence_distance, "> safety_distance");
  require(std::isfinite(gain) && gain > 0.0, "gain", gain, "> 0 m/s");
  require(std::isfinite(max_acceleration) && max_acceleration > 0.0, "max_acceleration",
          max_acceleration, "> 0 m/s²");
}

}  // namespace mindstep::controller
