#pragma once
// Health figures of one component, updated by its loop and read by the heartbeat publisher:
// loop period statistics (mean, jitter, max) since the last heartbeat, overruns, deadline
// misses, sample counters, state and the last warning.

#include <atomic>
#include <cstdint>
#include <mutex>
#include <string>

#include "common/running_stats.h"

namespace mindstep::runtime {

enum class ComponentState { Configuring, Ready, Running, Paused, Degraded, Stopping, Failed };

struct HealthSnapshot {
  ComponentState state;
  double loop_rate_hz;
  double period_mean_us, period_jitter_us, period_max_us;
  std::uint64_t period_count;
  std::uint64_t overruns, deadline_misses, samples_in, samples_out;
  std::string message;
};

class Health {
 public:
  void set_state(ComponentState s) { state_.store(s); }
  ComponentState state() const { return state_.load(); }
  void set_loop_rate(double hz) { rate_hz_.store(hz); }
  /// Records one measured loop period (called by the loop, O(1), no allocation).
  void add_period_us(double us) {
    std::lock_guard lock(mutex_);
    periods_.add(us);
  }
  void add_overrun() { overruns_.fetch_add(1, std::memory_order_relaxed); }
  void add_deadline_miss() { deadline_misses_.fetch_add(1, std::memory_order_relaxed); }
  void add_in(std::uint64_t n = 1) { in_.fetch_add(n, std::memory_order_relaxed); }
  void add_out(std::uint64_t n = 1) { out_.fetch_add(n, std::memory_order_relaxed); }
  void set_message(std::string m) {
    std::lock_guard lock(mutex_);
    message_ = std::move(m);
  }
  /// Figures since the previous snapshot (period statistics restart; counters are cumulative).
  HealthSnapshot snapshot_and_reset_periods() {
    std::lock_guard lock(mutex_);
    HealthSnapshot s{state_.load(),  rate_hz_.load(),  periods_.mean(),  periods_.stddev(),
                     periods_.max(), periods_.count(), overruns_.load(), deadline_misses_.load(),
                     in_.load(),     out_.load(),      message_};
    periods_.reset();
    return s;
  }
  std::uint64_t overruns() const { return overruns_.load(); }
  std::uint64_t deadline_misses() const { return deadline_misses_.load(); }

 private:
  std::atomic<ComponentState> state_{ComponentState::Configuring};
  std::atomic<double> rate_hz_{0.0};
  std::atomic<std::uint64_t> overruns_{0}, deadline_misses_{0}, in_{0}, out_{0};
  std::mutex mutex_;
  common::RunningStats periods_;
  std::string message_;
};

}  // namespace mindstep::runtime
