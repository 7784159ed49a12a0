#include "common/logging.h"

#include <spdlog/sinks/stdout_color_sinks.h>

#include <stdexcept>

namespace mindstep::common {

void init_logging(const std::string& component, const std::string& level) {
  const auto lvl = spdlog::level::from_str(level);
  if (lvl == spdlog::level::off && level != "off") {
    throw std::invalid_argument("log level '" + level +
                                "': expected one of trace, debug, info, warn, error, off");
  }
  auto logger = spdlog::stderr_color_mt(component);
  logger->set_pattern("[%H:%M:%S.%e] [%n] [%^%l%$] %v");
  logger->set_level(lvl);
  spdlog::set_default_logger(logger);
}

}  // namespace mindstep::common
