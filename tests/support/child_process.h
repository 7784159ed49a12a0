#pragma once
// Child processes for tests that run components against each other.

#include <signal.h>
#include <sys/types.h>

#include <string>
#include <vector>

namespace mindstep::test {

/// Starts args[0] with args (posix_spawn); -1 when it cannot be started (the test fails).
pid_t spawn(const std::vector<std::string>& args);

/// Sends `sig` (0: none) and waits; returns the exit code, or 128 + signal number. Sets pid to -1.
int stop(pid_t& pid, int sig = SIGTERM);

/// Stops a child that the test did not stop itself (a failed assertion returns early), so no
/// process outlives the test and holds CTest's output pipe open.
struct Reaper {
  pid_t& pid;
  ~Reaper() {
    if (pid > 0) stop(pid, SIGKILL);
  }
};

}  // namespace mindstep::test
