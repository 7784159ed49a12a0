#pragma once
// Starts component processes, watches them and stops them: SIGTERM first (components shut down
// cleanly on it), SIGKILL after a timeout. Each child runs in its own process group so a
// terminal's Ctrl-C reaches only the launcher, which then stops the children in order.

#include <sys/types.h>

#include <chrono>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace mindstep::launcher {

struct ChildExit {
  std::size_t index;
  int exit_code;  ///< exit status, or 128 + signal number when killed by a signal
};

class ProcessSupervisor {
 public:
  ~ProcessSupervisor();

  /// Starts argv[0] (resolved by the caller) and returns its index. Throws std::runtime_error
  /// naming the executable when it cannot be started.
  std::size_t start(const std::string& name, const std::vector<std::string>& argv);
  /// Non-blocking: the children that exited since the last call.
  std::vector<ChildExit> poll();
  /// SIGTERM to every running child (reverse start order), then SIGKILL after `timeout`.
  /// Returns the exits collected while stopping.
  std::vector<ChildExit> stop_all(std::chrono::milliseconds timeout);
  bool running(std::size_t index) const;
  std::size_t running_count() const;
  const std::string& name(std::size_t index) const { return children_[index].name; }
  pid_t pid(std::size_t index) const { return children_[index].pid; }

 private:
  struct Child {
    std::string name;
    pid_t pid = -1;
    bool running = false;
  };
  std::vector<Child> children_;
};

/// Finds an executable: a path with '/' as is; else next to `self_dir`, then on PATH.
std::optional<std::filesystem::path> find_executable(const std::string& name,
                                                     const std::filesystem::path& self_dir);

}  // namespace mindstep::launcher
