#pragma once
// The one check every controller configuration validator makes, so that all of them word a bad
// value the same way: "<Config>.<field> = <value>: expected <what>".

#include <stdexcept>
#include <string>

namespace mindstep::controller {

/// Throws std::invalid_argument naming the configuration struct, the field and its value unless
/// `ok`.
inline void require_field(const char* config, bool ok, const char* field, double value,
                          const char* expected) {
  if (!ok) {
    throw std::invalid_argument(std::string(config) + "." + field + " = " + std::to_string(value) +
                                ": expected " + expected);
  }
}

}  // namespace mindstep::controller
