#include "controller/waypoint.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <stdexcept>

namespace mindstep::controller {
namespace {

using ::testing::HasSubstr;

// Independent computations of §5: the projection by solving for the foot of the normal line,
// v by Gram-Schmidt of z against u (the paper's u × (z × u), normalized).
struct Reference {
  Eigen::Vector3d psg, u, v, pw_default;
  Reference(const Eigen::Vector3d& ps, const Eigen::Vector3d& pg, const Eigen::Vector3d& normal,
            double h) {
    const Eigen::Vector3d n = normal.normalized();
    const double t = n.dot(pg - ps);  // P_sg = P_s + t n with n·(P_sg - P_g) = 0
    psg = ps + t * n;
    u = (pg - psg).normalized();
    const Eigen::Vector3d z(0, 0, 1);
    v = (z - z.dot(u) * u).normalized();
    pw_default = pg - 0.5 * (pg - psg) + h * v;
  }
};

Eigen::Vector3d random_normal(std::mt19937& rng, double max_tilt) {
  std::uniform_real_distribution<double> tilt(0.0, max_tilt), az(-M_PI, M_PI);
  const double a = tilt(rng), b = az(rng);
  return Eigen::Vector3d(std::sin(a) * std::cos(b), std::sin(a) * std::sin(b), std::cos(a));
}

TEST(Waypoint, Eq8AndEq9MatchAnIndependentComputationAtEveryCommand) {
  std::mt19937 rng(20140901);
  std::uniform_real_distribution<double> coord(-0.5, 0.5);
  std::uniform_int_distribution<int> cmd(-1, 1);
  WaypointConfig config;
  config.height = 0.12;
  config.height_step = 0.004;
  config.min_height = -100.0;  // wide bounds: no clipping, eq. 9 verbatim
  config.max_height = 100.0;
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Vector3d ps(coord(rng), coord(rng), coord(rng) * 0.2);
    const Eigen::Vector3d pg(coord(rng) + 0.6, coord(rng), coord(rng) * 0.2 + 0.15);
    const Eigen::Vector3d n = random_normal(rng, 0.5);
    Waypoint w(config);
    w.reset(ps, pg, n);
    const Reference ref(ps, pg, n, config.height);
    EXPECT_LT((w.start_on_goal_plane() - ref.psg).norm(), 1e-12);
    EXPECT_LT((w.u() - ref.u).norm(), 1e-12);
    EXPECT_LT((w.v() - ref.v).norm(), 1e-12);
    EXPECT_LT((w.position() - ref.pw_default).norm(), 1e-12) << "eq. 8, trial " << trial;
    EXPECT_FALSE(w.degenerate());
    Eigen::Vector3d pw = Eigen::Vector3d::Zero();
    for (int t = 1; t <= 300; ++t) {
      const int c = cmd(rng);
      if (t == 1) {
        pw = ref.pw_default - config.height * ref.v +
             (config.height + c * config.height_step) * ref.v;
      } else {
        pw = pw + c * config.height_step * ref.v;
      }
      const WaypointStatus s = w.apply_command(c);
      EXPECT_FALSE(s.clipped());
      EXPECT_EQ(s.commands, t);
      ASSERT_LT((w.position() - pw).norm(), 1e-12) << "eq. 9, trial " << trial << " t = " << t;
    }
  }
}

TEST(Waypoint, HorizontalGoalSurfaceGivesVEqualZ) {
  Waypoint w;
  w.reset({0.02, 0.095, 0.0}, {0.53, 0.095, 0.15}, {0, 0, 1});
  EXPECT_LT((w.v() - Eigen::Vector3d::UnitZ()).norm(), 1e-15);
  EXPECT_LT((w.u() - Eigen::Vector3d::UnitX()).norm(), 1e-15);
  // Mid-point of the path on the step plane, h = 0.10 above it.
  EXPECT_LT((w.position() - Eigen::Vector3d(0.275, 0.095, 0.25)).norm(), 1e-15);
  EXPECT_LT((w.start_on_goal_plane() - Eigen::Vector3d(0.02, 0.095, 0.15)).norm(), 1e-15);
}

TEST(Waypoint, InclinedGoalSurfaceGivesVNormalToUInTheUZPlane) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::Vector3d n = random_normal(rng, 0.8);
    Waypoint w;
    w.reset({0.0, 0.0, 0.0}, {0.4, 0.1, 0.2}, n);
    const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
    EXPECT_NEAR(w.v().norm(), 1.0, 1e-12);
    EXPECT_NEAR(w.v().dot(w.u()), 0.0, 1e-12);
    EXPECT_NEAR(w.v().dot(w.u().cross(z).normalized()), 0.0, 1e-12);  // in span(u, z)
    EXPECT_GT(w.v().dot(z), 0.0);           // "generalized vertical": upward
    EXPECT_NEAR(w.u().dot(n), 0.0, 1e-12);  // u lies in the goal plane
  }
}

TEST(Waypoint, HeightIsBoundedAndClipsAreReported) {
  WaypointConfig config;
  config.height = 0.10;
  config.height_step = 0.03;
  config.min_height = 0.02;
  config.max_height = 0.16;
  Waypoint w(config);
  w.reset({0, 0, 0}, {0.5, 0, 0.15}, {0, 0, 1});
  EXPECT_FALSE(w.apply_command(-1).clipped());  // 0.07
  EXPECT_FALSE(w.apply_command(-1).clipped());  // 0.04
  WaypointStatus s = w.apply_command(-1);       // 0.01 asked
  EXPECT_EQ(s.clip, WaypointClip::AtMinimum);
  EXPECT_NEAR(s.requested_height, 0.01, 1e-12);
  EXPECT_NEAR(s.height, 0.02, 1e-12);
  EXPECT_NEAR(w.position().z(), 0.15 + 0.02, 1e-12);  // never below the step plus the margin
  s = w.apply_command(-1);
  EXPECT_EQ(s.clip, WaypointClip::AtMinimum);
  EXPECT_NEAR(w.height(), 0.02, 1e-12);
  s = w.apply_command(+1);  // leaves the bound at once
  EXPECT_FALSE(s.clipped());
  EXPECT_NEAR(w.height(), 0.05, 1e-12);
  for (int i = 0; i < 3; ++i) w.apply_command(+1);  // 0.08, 0.11, 0.14
  s = w.apply_command(+1);
  EXPECT_EQ(s.clip, WaypointClip::AtMaximum);
  EXPECT_NEAR(s.height, 0.16, 1e-12);
  EXPECT_NEAR(w.position().z(), 0.15 + 0.16, 1e-12);
  s = w.apply_command(2);
  EXPECT_EQ(s.clip, WaypointClip::InvalidCommand);
  EXPECT_NEAR(w.height(), 0.16, 1e-12);
  EXPECT_EQ(s.commands, 9);  // the invalid one does not count as a t of eq. 9
  EXPECT_STREQ(waypoint_clip_name(WaypointClip::AtMinimum), "at minimum height");
}

TEST(Waypoint, ResetRestoresTheDefaultHeight) {
  Waypoint w;
  w.reset({0, 0, 0}, {0.5, 0, 0.15}, {0, 0, 1});
  w.apply_command(1);
  w.apply_command(1);
  w.reset({0, 0, 0}, {0.5, 0, 0.15}, {0, 0, 1});
  EXPECT_EQ(w.commands(), 0);
  EXPECT_DOUBLE_EQ(w.height(), WaypointConfig{}.height);
}

TEST(Waypoint, ThresholdPlaneLiesAtTheFractionAndIgnoresCommands) {
  WaypointConfig config;
  config.threshold_fraction = 0.6;
  Waypoint w(config);
  const Eigen::Vector3d ps(0.02, 0.095, 0.0), pg(0.53, 0.095, 0.15);
  w.reset(ps, pg, {0, 0, 1});
  const Eigen::Vector3d expected_point = ps + 0.6 * (w.position() - ps);
  EXPECT_LT((w.threshold_point() - expected_point).norm(), 1e-15);
  EXPECT_LT((w.threshold_normal() - Eigen::Vector3d::UnitX()).norm(), 1e-15);
  EXPECT_FALSE(w.crossed(ps));
  EXPECT_TRUE(w.crossed(w.position()));
  EXPECT_TRUE(w.crossed(pg));
  const double x_plane = expected_point.x();
  EXPECT_FALSE(w.crossed({x_plane - 1e-6, 0.3, 0.5}));  // height and side do not matter
  EXPECT_TRUE(w.crossed({x_plane + 1e-6, -0.3, 0.0}));
  EXPECT_NEAR(w.threshold_distance({x_plane + 0.1, 0, 0}), 0.1, 1e-12);
  for (int i = 0; i < 10; ++i) w.apply_command(1);
  EXPECT_NEAR(w.threshold_distance({x_plane + 0.1, 0, 0}), 0.1, 1e-12);
}

TEST(Waypoint, StartAboveTheGoalIsDegenerateAndUsesTheFallbackDirection) {
  Waypoint w;
  w.reset({0.3, 0.1, 0.4}, {0.3, 0.1, 0.15}, {0, 0, 1}, {0, 1, 0});
  EXPECT_TRUE(w.degenerate());
  EXPECT_LT((w.u() - Eigen::Vector3d::UnitY()).norm(), 1e-15);
  EXPECT_LT((w.v() - Eigen::Vector3d::UnitZ()).norm(), 1e-15);
  EXPECT_LT((w.position() - Eigen::Vector3d(0.3, 0.1, 0.25)).norm(), 1e-15);
}

TEST(Waypoint, ConfigValidationNamesTheField) {
  const auto error = [](WaypointConfig c) {
    try {
      Waypoint w(c);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  WaypointConfig c;
  c.height_step = 0.0;
  EXPECT_THAT(error(c), HasSubstr("height_step"));
  c = {};
  c.max_height = 0.01;
  EXPECT_THAT(error(c), HasSubstr("max_height"));
  c = {};
  c.height = 0.5;
  EXPECT_THAT(error(c), HasSubstr("WaypointConfig.height"));
  c = {};
  c.threshold_fraction = 0.0;
  EXPECT_THAT(error(c), HasSubstr("threshold_fraction"));
  c = {};
  c.gravity.setZero();
  EXPECT_THAT(error(c), HasSubstr("gravity"));
  c = {};
  c.min_height = std::nan("");
  EXPECT_THAT(error(c), HasSubstr("min_height"));
}

}  // namespace
}  // namespace mindstep::controller
