#include "controller/reference_shaper.h"

#include <gtest/gtest.h>

#include <cmath>

namespace mindstep::controller {
namespace {

// From rest towards a 0.4 m jump: the critically damped law alone would ask ω² · 0.4 m at once;
// the reference speeds up at max_acceleration, never passes max_speed, and brakes onto the
// target without overshoot (braking is not limited).
TEST(SecondOrderReference, SpeedsUpAtTheAccelerationLimitAndDoesNotOvershoot) {
  const double omega = 6.0, max_speed = 0.25, max_acceleration = 2.0, dt = 1e-3;
  const Eigen::Vector3d target(0.3, 0.0, 0.264575131106459);  // |target| = 0.4 m
  ASSERT_NEAR(target.norm(), 0.4, 1e-12);
  SecondOrderReference r;
  r.reset(Eigen::Vector3d::Zero());
  Eigen::Vector3d v_before = Eigen::Vector3d::Zero();
  double max_seen_acceleration = 0.0, max_seen_speed = 0.0, max_progress = 0.0;
  const Eigen::Vector3d direction = target.normalized();
  for (int k = 0; k < 5000; ++k) {
    r.step(target, omega, max_speed, max_acceleration, dt);
    const Eigen::Vector3d a = (r.velocity() - v_before) / dt;
    if (a.dot(r.velocity()) > 0.0)
      max_seen_acceleration = std::max(max_seen_acceleration, a.norm());
    v_before = r.velocity();
    max_seen_speed = std::max(max_seen_speed, r.velocity().norm());
    max_progress = std::max(max_progress, r.position().dot(direction));
    if (k == 0) {
      // The first step: exactly the limit, along the jump (ω² · 0.4 = 14.4 m/s² unlimited).
      EXPECT_NEAR(r.velocity().norm(), max_acceleration * dt, 1e-15);
      EXPECT_NEAR(r.velocity().normalized().dot(direction), 1.0, 1e-12);
    }
  }
  EXPECT_LE(max_seen_acceleration, max_acceleration * (1.0 + 1e-9));
  EXPECT_LE(max_seen_speed, max_speed * (1.0 + 1e-12));
  EXPECT_LE(max_progress, 0.4 + 1e-9) << "overshoot";
  EXPECT_NEAR((r.position() - target).norm(), 0.0, 1e-6);
  // Speeding up from rest to max_speed at 2 m/s² takes 0.125 s: the time to go 0.4 m is at least
  // that of the trapezoid (0.125 s ramp + cruise), 0.4 / 0.25 + 0.0625 s.
  SecondOrderReference t;
  t.reset(Eigen::Vector3d::Zero());
  int steps = 0;
  while (t.position().dot(direction) < 0.3 && steps < 5000) {
    t.step(target, omega, max_speed, max_acceleration, dt);
    ++steps;
  }
  EXPECT_GE(steps * dt, 0.3 / max_speed + 0.5 * max_speed / max_acceleration - 2 * dt);
}

TEST(ReferenceShaperConfig, RejectsNonPositiveAccelerationLimits) {
  ReferenceShaperConfig c;
  c.com_max_acceleration = 0.0;
  EXPECT_THROW(c.validate(), std::invalid_argument);
  c = ReferenceShaperConfig{};
  c.moving_max_acceleration = NAN;
  EXPECT_THROW(c.validate(), std::invalid_argument);
}

}  // namespace
}  // namespace mindstep::controller
