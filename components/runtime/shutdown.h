#pragma once
// Cooperative shutdown on SIGINT/SIGTERM: the handler only sets an atomic flag (the one thing a
// signal handler may safely do); every loop polls it and exits promptly.

#include <atomic>
#include <chrono>

namespace mindstep::runtime {

class Shutdown {
 public:
  /// Installs the SIGINT/SIGTERM handlers (idempotent).
  static void install_signal_handlers();
  static bool requested() { return flag().load(std::memory_order_relaxed); }
  static void request() { flag().store(true); }
  /// Clears the flag (tests that run several components in one process).
  static void reset() { flag().store(false); }
  /// Sleeps up to `d`, returning early (true) when shutdown is requested.
  static bool wait_for(std::chrono::nanoseconds d);

 private:
  static std::atomic<bool>& flag();
};

}  // namespace mindstep::runtime
