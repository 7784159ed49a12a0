// shape_box_distance against independent geometry: the state that aborted the controller inside
// FCL's libccd EPA (a sole tilted by 0.7 mrad, one corner 0.05 mm into the floor), separated
// shapes against FCL's own signed query, and a sphere's penetration against its closed form.

#include "controller/shape_box_distance.h"

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/distance.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <random>

namespace mindstep::controller {
namespace {

double fcl_signed_distance(const fcl::CollisionGeometryd& a, const Eigen::Isometry3d& pa,
                           const fcl::CollisionGeometryd& b, const Eigen::Isometry3d& pb,
                           Eigen::Vector3d* on_a = nullptr) {
  fcl::DistanceRequestd request;
  request.enable_nearest_points = true;
  request.enable_signed_distance = true;
  request.gjk_solver_type = fcl::GST_LIBCCD;
  fcl::DistanceResultd result;
  fcl::distance(&a, fcl::Transform3d(pa.matrix()), &b, fcl::Transform3d(pb.matrix()), request,
                result);
  if (on_a != nullptr) *on_a = result.nearest_points[0];
  return result.min_distance;
}

// The HRP-2 sole box and the floor of every scene, where the controller aborted (recorded from
// a mindstep-climb run on stair, 2 % missed steps).
struct AbortingState {
  std::shared_ptr<fcl::Boxd> sole = std::make_shared<fcl::Boxd>(0.23, 0.14, 0.06);
  std::shared_ptr<fcl::Boxd> floor = std::make_shared<fcl::Boxd>(10.0, 10.0, 0.1);
  Eigen::Vector3d floor_half{5.0, 5.0, 0.05};
  Eigen::Isometry3d sole_pose = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d floor_pose = Eigen::Isometry3d::Identity();
  AbortingState() {
    sole_pose.matrix().topRows<3>() << 0.99999998640726773, -5.3120995326802362e-05,
        0.00015608851507743673, 0.019494836847302605, 5.322657448660062e-05, 0.9999997697712445,
        -0.0006764794080751646, 0.09499297965165561, -0.0001560525438819016, 0.0006764877069369013,
        0.99999975900596394, 0.030047373990721798;
    floor_pose.translation().z() = -0.05;
  }
};

TEST(ShapeBoxDistance, TheStateThatAbortedFclGivesTheCornersDepth) {
  const AbortingState s;
  // Does this FCL still abort there? In a child process, for the record (a fixed FCL would not).
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    std::freopen("/dev/null", "w", stderr);
    fcl_signed_distance(*s.sole, s.sole_pose, *s.floor, s.floor_pose);
    std::_Exit(0);
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  std::printf("FCL's libccd signed distance on this state: %s\n",
              WIFSIGNALED(status) ? "aborts" : "returns");

  ShapeBoxDistance r;
  ASSERT_TRUE(shape_box_distance(*s.sole, s.sole_pose, *s.floor, s.floor_pose, s.floor_half, r));
  // Independent: the lowest of the sole box's 8 corners against the floor's top at z = 0.
  double lowest = 1.0;
  for (const double x : {-0.115, 0.115}) {
    for (const double y : {-0.07, 0.07}) {
      for (const double z : {-0.03, 0.03}) {
        lowest = std::min(lowest, (s.sole_pose * Eigen::Vector3d(x, y, z)).z());
      }
    }
  }
  ASSERT_LT(lowest, 0.0);
  EXPECT_NEAR(r.distance, lowest, 1e-6);
  EXPECT_LT((r.direction - Eigen::Vector3d(0.0, 0.0, -1.0)).norm(), 1e-3);  // into the floor
  EXPECT_NEAR(r.on_box.z(), 0.0, 1e-3);
}

TEST(ShapeBoxDistance, SeparatedShapesMatchFclsSignedQuery) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Eigen::Vector3d half(0.2, 0.3, 0.1);
  const auto box = std::make_shared<fcl::Boxd>(2 * half.x(), 2 * half.y(), 2 * half.z());
  Eigen::Isometry3d box_pose = Eigen::Isometry3d::Identity();
  box_pose.translation() << 0.3, 0.0, 0.1;
  const std::shared_ptr<fcl::CollisionGeometryd> shapes[] = {
      std::make_shared<fcl::Boxd>(0.1, 0.06, 0.04), std::make_shared<fcl::Cylinderd>(0.04, 0.2)};
  int separated = 0;
  for (const auto& shape : shapes) {
    for (int i = 0; i < 2000; ++i) {
      Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
      pose.linear() =
          Eigen::Quaterniond(Eigen::Vector4d(u(rng), u(rng), u(rng), u(rng)).normalized())
              .toRotationMatrix();
      pose.translation() =
          box_pose.translation() + Eigen::Vector3d(0.35 * u(rng), 0.45 * u(rng), 0.25 * u(rng));
      ShapeBoxDistance r;
      ASSERT_TRUE(shape_box_distance(*shape, pose, *box, box_pose, half, r));
      if (r.distance <= 1e-4) continue;
      ++separated;
      Eigen::Vector3d on_shape;
      EXPECT_NEAR(r.distance, fcl_signed_distance(*shape, pose, *box, box_pose, &on_shape), 1e-9);
      EXPECT_LT((r.on_shape - on_shape).norm(), 1e-9);
      EXPECT_NEAR(r.direction.dot(r.on_box - r.on_shape), r.distance, 1e-9);
    }
  }
  EXPECT_GT(separated, 2000);
}

TEST(ShapeBoxDistance, ASpheresPenetrationIsItsClosedForm) {
  const Eigen::Vector3d half(0.2, 0.3, 0.1);
  const auto box = std::make_shared<fcl::Boxd>(2 * half.x(), 2 * half.y(), 2 * half.z());
  const auto sphere = std::make_shared<fcl::Sphered>(0.05);
  const Eigen::Isometry3d box_pose = Eigen::Isometry3d::Identity();
  for (const double depth : {1e-5, 1e-3, 0.02, 0.049}) {
    // Centre above the top face by radius - depth, off the edges: depth into the top face.
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation() << 0.05, -0.1, half.z() + 0.05 - depth;
    ShapeBoxDistance r;
    ASSERT_TRUE(shape_box_distance(*sphere, pose, *box, box_pose, half, r)) << depth;
    EXPECT_NEAR(r.distance, -depth, 1e-6) << depth;
    EXPECT_LT((r.direction - Eigen::Vector3d(0.0, 0.0, -1.0)).norm(), 1e-6) << depth;
  }
}

}  // namespace
}  // namespace mindstep::controller
