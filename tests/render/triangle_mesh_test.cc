// Triangulated primitives against their analytic areas and volumes (outward winding gives a
// positive enclosed volume by the divergence theorem).

#include "render/triangle_mesh.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace mindstep::render {
namespace {

Eigen::Isometry3d some_pose() {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  pose.translation() = Eigen::Vector3d(0.3, -1.2, 2.0);
  return pose;
}

TEST(TriangleMesh, BoxAreaVolumeAndBounds) {
  const Eigen::Vector3d half(0.1, 0.2, 0.3);
  TriangleMesh mesh;
  mesh.add_box(some_pose(), half, {1, 0, 0});
  EXPECT_EQ(mesh.size(), 12u);
  EXPECT_NEAR(mesh.surface_area(), 8.0 * (0.1 * 0.2 + 0.2 * 0.3 + 0.1 * 0.3), 1e-12);
  EXPECT_NEAR(mesh.signed_volume(), 8.0 * 0.1 * 0.2 * 0.3, 1e-12);  // > 0: outward winding

  TriangleMesh axis_aligned;
  Eigen::Isometry3d shifted = Eigen::Isometry3d::Identity();
  shifted.translation() = Eigen::Vector3d(1, 2, 3);
  axis_aligned.add_box(shifted, half, {1, 0, 0});
  EXPECT_TRUE(axis_aligned.bounds().min().isApprox(Eigen::Vector3d(0.9, 1.8, 2.7)));
  EXPECT_TRUE(axis_aligned.bounds().max().isApprox(Eigen::Vector3d(1.1, 2.2, 3.3)));
}

TEST(TriangleMesh, CylinderMatchesInscribedPrism) {
  const double r = 0.05, length = 0.2;
  const int n = 24;
  TriangleMesh mesh;
  mesh.add_cylinder(some_pose(), r, length, {0, 1, 0}, n);
  // Exact for the inscribed regular n-gon prism.
  const double polygon_area = 0.5 * n * r * r * std::sin(2.0 * std::numbers::pi / n);
  EXPECT_NEAR(mesh.signed_volume(), polygon_area * length, 1e-12);
  const double side = 2.0 * r * std::sin(std::numbers::pi / n);
  EXPECT_NEAR(mesh.surface_area(), 2.0 * polygon_area + n * side * length, 1e-12);
}

TEST(TriangleMesh, SphereApproachesAnalyticVolume) {
  TriangleMesh coarse, fine;
  coarse.add_sphere({1, 2, 3}, 0.5, {0, 0, 1}, 12);
  fine.add_sphere({1, 2, 3}, 0.5, {0, 0, 1}, 48);
  const double exact = 4.0 / 3.0 * std::numbers::pi * 0.125;
  EXPECT_LT(coarse.signed_volume(), exact);  // inscribed polyhedron
  EXPECT_GT(fine.signed_volume(), coarse.signed_volume());
  EXPECT_NEAR(fine.signed_volume(), exact, 0.01 * exact);
  EXPECT_TRUE(fine.bounds().center().isApprox(Eigen::Vector3d(1, 2, 3), 1e-9));
}

TEST(TriangleMesh, RejectsBadSizes) {
  TriangleMesh mesh;
  EXPECT_THROW(mesh.add_box(Eigen::Isometry3d::Identity(), {0.1, 0.0, 0.1}, {1, 1, 1}),
               std::invalid_argument);
  EXPECT_THROW(mesh.add_cylinder(Eigen::Isometry3d::Identity(), -0.1, 0.2, {1, 1, 1}),
               std::invalid_argument);
  EXPECT_THROW(mesh.add_sphere({0, 0, 0}, 0.1, {1, 1, 1}, 2), std::invalid_argument);
  EXPECT_EQ(mesh.size(), 0u);
}

}  // namespace
}  // namespace mindstep::render
