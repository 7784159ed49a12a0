#include "runtime/periodic_loop.h"

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "common/clock.h"

using namespace mindstep::runtime;

// The loop keeps an absolute schedule: N ticks at period P take N*P of wall time, even when
// single ticks are late (no drift), and slow ticks are counted as overruns.
TEST(PeriodicLoop, AbsoluteScheduleDoesNotDrift) {
  Health health;
  PeriodicLoop loop(std::chrono::milliseconds(2), &health);
  const auto t0 = mindstep::common::monotonic_ns();
  const auto n = loop.run([](std::uint64_t k) { return k + 1 < 100; });
  const double elapsed_ms = (mindstep::common::monotonic_ns() - t0) * 1e-6;
  EXPECT_EQ(n, 100u);
  // 99 periods between the first and the last tick; a loose bound, this is no timing test.
  EXPECT_GT(elapsed_ms, 99 * 2.0 - 0.5);
  const auto s = health.snapshot_and_reset_periods();
  EXPECT_EQ(s.period_count, 99u);
  EXPECT_NEAR(s.period_mean_us, 2000.0, 500.0);
  EXPECT_DOUBLE_EQ(s.loop_rate_hz, 500.0);
}

TEST(PeriodicLoop, CountsOverrunsAndSkipsMissedDeadlines) {
  Health health;
  PeriodicLoop loop(std::chrono::milliseconds(1), &health);
  const auto n = loop.run([](std::uint64_t k) {
    if (k == 3) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    return k + 1 < 10;
  });
  EXPECT_EQ(n, 10u);
  EXPECT_GE(loop.overruns(), 1u);
  EXPECT_EQ(health.overruns(), loop.overruns());
}

TEST(PeriodicLoop, RejectsNonPositivePeriod) {
  EXPECT_THROW(PeriodicLoop(std::chrono::nanoseconds(0)), std::invalid_argument);
}
