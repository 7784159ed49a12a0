#pragma once
// Locating the read-only shared material (real EEG recordings, third-party robot models).
// A user's fresh machine has none, so tests that need it skip with a message naming what is
// missing.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace mindstep::test {

/// The shared folder: $MINDSTEP_SHARED_DIR if set, else the build's default (../shared next to the
/// source tree). The path may not exist.
std::filesystem::path shared_dir();

/// The repository's source root ($MINDSTEP_SOURCE_DIR, set by CTest).
std::filesystem::path source_dir();

/// shared_dir()/relative if it exists, else an empty path.
std::filesystem::path shared_path(const std::string& relative);

}  // namespace mindstep::test

/// Skips the current test, naming the missing shared file, when it does not exist.
#define MINDSTEP_REQUIRE_SHARED(var, relative)                                               \
  const std::filesystem::path var = ::mindstep::test::shared_path(relative);                 \
  if (var.empty()) {                                                                         \
    GTEST_SKIP() << "shared data missing: " << (::mindstep::test::shared_dir() / (relative)) \
                 << " (set MINDSTEP_SHARED_DIR to the shared folder to run this test)";      \
  }
