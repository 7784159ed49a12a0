#pragma once
// Cooperative cancellation of the decoder's long offline computations (preprocessing whole
// recordings, building the covariance dataset, the eq. 4 solver, cross-validation), so that a
// process running `train` or `evaluate` stops within a second of SIGTERM. The core knows nothing of
// signals or DDS: the process hands it a function that reads its stop flag.

#include <stdexcept>
#include <string>

namespace mindstep::decoder {

/// Thrown when a StopCheck reports a stop request; the message says what was interrupted.
class StopRequested : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A function polled between units of work of at most ~0.1 s on a busy core (empty: never stop).
/// It must be cheap and thread-safe, e.g. runtime::Shutdown::requested.
struct StopCheck {
  bool (*requested)() = nullptr;

  /// Throws StopRequested("stopped on request while <doing>") if a stop was requested.
  void poll(const char* doing) const {
    if (requested != nullptr && requested()) throw_stopped(doing);
  }

  [[noreturn]] static void throw_stopped(const std::string& doing);
};

}  // namespace mindstep::decoder
