#pragma once
// A fixed-rate loop on absolute deadlines (clock_nanosleep TIMER_ABSTIME on CLOCK_MONOTONIC), so
// errors do not accumulate: tick k is due at start + k * period. Measures the period between
// successive ticks and counts overruns (a tick that ends after the next deadline). After an
// overrun the schedule skips missed deadlines instead of bursting to catch up.

#include <chrono>
#include <cstdint>
#include <functional>

#include "runtime/health.h"

namespace mindstep::runtime {

class PeriodicLoop {
 public:
  /// `health` (optional) receives the period statistics and overruns.
  explicit PeriodicLoop(std::chrono::nanoseconds period, Health* health = nullptr);

  /// Calls tick(k) at each deadline until it returns false or shutdown is requested
  /// (runtime::Shutdown) or stop() is called. Returns the number of ticks run.
  std::uint64_t run(const std::function<bool(std::uint64_t)>& tick);
  void stop() { stop_ = true; }

  std::uint64_t overruns() const { return overruns_; }
  std::chrono::nanoseconds period() const { return period_; }

 private:
  std::chrono::nanoseconds period_;
  Health* health_;
  std::uint64_t overruns_ = 0;
  volatile bool stop_ = false;
};

}  // namespace mindstep::runtime
