#include "support/shared_data.h"

#include <cstdlib>

namespace mindstep::test {

std::filesystem::path shared_dir() {
  if (const char* env = std::getenv("MINDSTEP_SHARED_DIR"); env != nullptr && *env != '\0') {
    return env;
  }
  return MINDSTEP_DEFAULT_SHARED_DIR;
}

std::filesystem::path source_dir() {
  if (const char* env = std::getenv("MINDSTEP_SOURCE_DIR"); env != nullptr && *env != '\0') {
    return env;
  }
  return std::filesystem::current_path();
}

std::filesystem::path shared_path(const std::string& relative) {
  std::filesystem::path p = shared_dir() / relative;
  std::error_code ec;
  return std::filesystem::exists(p, ec) ? p : std::filesystem::path{};
}

}  // namespace mindstep::test
