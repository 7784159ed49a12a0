#pragma once
// Time stamps carried by every sample. Wall-clock (CLOCK_REALTIME) nanoseconds, so stamps from
// processes on different machines compare when their clocks are synchronised (PTP/NTP).

#include <chrono>
#include <cstdint>

namespace mindstep::common {

/// Wall-clock time in nanoseconds since the Unix epoch.
inline std::int64_t wall_time_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

/// Monotonic time in nanoseconds (for periods and durations within one process).
inline std::int64_t monotonic_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

}  // namespace mindstep::common
