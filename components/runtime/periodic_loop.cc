#include "runtime/periodic_loop.h"

#include <ctime>
#include <stdexcept>

#include "runtime/shutdown.h"

namespace mindstep::runtime {

namespace {
std::int64_t to_ns(const timespec& t) { return std::int64_t(t.tv_sec) * 1'000'000'000 + t.tv_nsec; }
timespec from_ns(std::int64_t ns) {
  timespec t;
  t.tv_sec = static_cast<time_t>(ns / 1'000'000'000);
  t.tv_nsec = static_cast<long>(ns % 1'000'000'000);
  return t;
}
std::int64_t now_ns() {
  timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return to_ns(t);
}
}  // namespace

PeriodicLoop::PeriodicLoop(std::chrono::nanoseconds period, Health* health)
    : period_(period), health_(health) {
  if (period.count() <= 0) throw std::invalid_argument("PeriodicLoop: period must be positive");
  if (health_) health_->set_loop_rate(1e9 / static_cast<double>(period.count()));
}

std::uint64_t PeriodicLoop::run(const std::function<bool(std::uint64_t)>& tick) {
  const std::int64_t p = period_.count();
  std::int64_t next = now_ns();
  std::int64_t last_start = -1;
  std::uint64_t k = 0;
  while (!stop_ && !Shutdown::requested()) {
    timespec ts = from_ns(next);
    while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) != 0) {
      if (Shutdown::requested()) return k;  // EINTR from SIGINT/SIGTERM
    }
    const std::int64_t start = now_ns();
    if (last_start >= 0 && health_)
      health_->add_period_us(static_cast<double>(start - last_start) * 1e-3);
    last_start = start;
    if (!tick(k++)) break;
    next += p;
    const std::int64_t end = now_ns();
    if (end > next) {
      ++overruns_;
      if (health_) health_->add_overrun();
      // Skip the deadlines already missed; keep the phase of the original schedule.
      next += ((end - next) / p + 1) * p;
    }
  }
  return k;
}

}  // namespace mindstep::runtime
