#pragma once
// Logging for every component: spdlog to stderr with the component name, level from the command
// line. Configure-time problems are logged and thrown; the cyclic loops log rate-limited.

#include <spdlog/spdlog.h>

#include <string>

namespace mindstep::common {

/// Sets up the default logger ("[time] [component] [level] message") at the given level
/// ("trace", "debug", "info", "warn", "error", "off"); throws std::invalid_argument otherwise.
void init_logging(const std::string& component, const std::string& level = "info");

}  // namespace mindstep::common
