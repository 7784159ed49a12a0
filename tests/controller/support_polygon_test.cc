#include "controller/support_polygon.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace mindstep::controller {
namespace {

// Euclidean distance from p to the segment ab (independent of the hull code).
double segment_distance(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                        const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (p - (a + t * ab)).norm();
}

TEST(SupportPolygon, TwoSolesSideBySide) {
  // Two 0.23 x 0.14 m soles 0.19 m apart (half-sitting), plus their centres (interior points).
  std::vector<Eigen::Vector2d> points;
  for (const double y : {0.095, -0.095}) {
    for (const double sx : {-1.0, 1.0}) {
      for (const double sy : {-1.0, 1.0}) points.emplace_back(0.115 * sx, y + 0.07 * sy);
    }
    points.emplace_back(0.0, y);
  }
  std::vector<Eigen::Vector2d> hull(points.size() + 1);
  const std::size_t n = convex_hull(points, hull);
  ASSERT_EQ(n, 4u);  // the outer rectangle 0.23 x 0.33
  hull.resize(n);
  // Counter-clockwise.
  double area = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    area += hull[i].x() * hull[(i + 1) % n].y() - hull[(i + 1) % n].x() * hull[i].y();
  }
  EXPECT_NEAR(0.5 * area, 0.23 * 0.33, 1e-12);
  EXPECT_NEAR(signed_distance_inside(hull, Eigen::Vector2d(0.0, 0.0)), 0.115, 1e-12);
  EXPECT_NEAR(signed_distance_inside(hull, Eigen::Vector2d(0.1, 0.0)), 0.015, 1e-12);
  EXPECT_NEAR(signed_distance_inside(hull, Eigen::Vector2d(0.0, 0.16)), 0.005, 1e-12);
  EXPECT_NEAR(signed_distance_inside(hull, Eigen::Vector2d(0.135, 0.0)), -0.02, 1e-12);
  // Beyond a corner: the farthest-violated edge line, not the Euclidean distance.
  EXPECT_NEAR(signed_distance_inside(hull, Eigen::Vector2d(0.145, 0.205)), -0.04, 1e-12);
}

TEST(SupportPolygon, RandomSetsAgainstPointToSegmentDistances) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<Eigen::Vector2d> points(3 + trial % 14);
    for (Eigen::Vector2d& p : points) p = Eigen::Vector2d(u(rng), u(rng));
    const std::vector<Eigen::Vector2d> original = points;
    std::vector<Eigen::Vector2d> hull(points.size() + 1);
    hull.resize(convex_hull(points, hull));
    ASSERT_GE(hull.size(), 3u);
    const std::size_t n = hull.size();
    for (std::size_t i = 0; i < n; ++i) {
      // Strictly convex, counter-clockwise, and made of input points.
      const Eigen::Vector2d e1 = hull[(i + 1) % n] - hull[i];
      const Eigen::Vector2d e2 = hull[(i + 2) % n] - hull[(i + 1) % n];
      ASSERT_GT(e1.x() * e2.y() - e1.y() * e2.x(), 0.0) << "trial " << trial;
      ASSERT_NE(std::find(original.begin(), original.end(), hull[i]), original.end());
    }
    for (const Eigen::Vector2d& p : original) {
      ASSERT_GE(signed_distance_inside(hull, p), -1e-12) << "trial " << trial;
    }
    for (int q = 0; q < 20; ++q) {
      const Eigen::Vector2d p(u(rng), u(rng));
      double boundary = INFINITY;
      for (std::size_t i = 0; i < n; ++i) {
        boundary = std::min(boundary, segment_distance(p, hull[i], hull[(i + 1) % n]));
      }
      const double d = signed_distance_inside(hull, p);
      if (d >= 0.0) {
        EXPECT_NEAR(d, boundary, 1e-12) << "trial " << trial;  // inside: exact
      } else {
        EXPECT_LE(-d, boundary + 1e-12) << "trial " << trial;  // outside: a lower bound
      }
    }
  }
}

TEST(SupportPolygon, DegenerateAndUndersizedInput) {
  std::vector<Eigen::Vector2d> points = {{0.0, 0.0}, {0.1, 0.0}};
  std::vector<Eigen::Vector2d> hull(3);
  EXPECT_EQ(convex_hull(points, hull), 2u);
  EXPECT_EQ(signed_distance_inside(std::span<const Eigen::Vector2d>(hull.data(), 2),
                                   Eigen::Vector2d(0.05, 0.0)),
            -INFINITY);
  std::vector<Eigen::Vector2d> three = {{0.0, 0.0}, {0.1, 0.0}, {0.0, 0.1}};
  std::vector<Eigen::Vector2d> small(3);
  EXPECT_THROW(convex_hull(three, small), std::invalid_argument);
}

}  // namespace
}  // namespace mindstep::controller
