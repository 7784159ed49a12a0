// Friction pyramid edges lie on the Coulomb cone, and nonnegative combinations stay inside it.
#include "planner/friction_cone.h"

#include <gtest/gtest.h>

#include <random>

namespace mindstep::planner {
namespace {

TEST(FrictionCone, EdgesLieOnTheConeOfATiltedSurface) {
  Eigen::Isometry3d surface = Eigen::Isometry3d::Identity();
  surface.linear() =
      Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  surface.translation() = Eigen::Vector3d(0.3, -0.2, 0.8);
  const double mu = 0.6;
  const Eigen::Vector3d n = surface.linear().col(2);
  for (const Eigen::Vector3d& e : friction_pyramid(surface, mu)) {
    EXPECT_NEAR(e.norm(), 1.0, 1e-12);
    const double fn = e.dot(n);
    EXPECT_GT(fn, 0.0);
    EXPECT_NEAR((e - fn * n).norm(), mu * fn, 1e-12);  // on the cone surface
    EXPECT_NEAR(friction_cone_violation(e, n, mu), 0.0, 1e-12);
  }
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> w(0.0, 100.0);
  const auto edges = friction_pyramid(surface, mu);
  for (int i = 0; i < 100; ++i) {
    const Eigen::Vector3d f =
        w(rng) * edges[0] + w(rng) * edges[1] + w(rng) * edges[2] + w(rng) * edges[3];
    EXPECT_LE(friction_cone_violation(f, n, mu), 1e-9);
  }
}

TEST(FrictionCone, ViolationMeasuresSlidingAndPulling) {
  const Eigen::Vector3d n = Eigen::Vector3d::UnitZ();
  EXPECT_NEAR(friction_cone_violation({10, 0, 10}, n, 0.5), 5.0, 1e-12);
  EXPECT_NEAR(friction_cone_violation({0, 0, -3}, n, 0.5), 3.0, 1e-12);
  EXPECT_EQ(friction_cone_violation({1, 1, 10}, n, 0.5), 0.0);
  EXPECT_THROW(friction_pyramid(Eigen::Isometry3d::Identity(), 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace mindstep::planner
