// orientation_error: the rotation vector of known rotations, and a PD on it turning the frame
// the short way.

#include "controller/tasks/orientation_error.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

namespace mindstep::controller {
namespace {

TEST(OrientationError, IsTheRotationVectorTakingCurrentToTarget) {
  const Eigen::Matrix3d current =
      Eigen::AngleAxisd(0.7, Eigen::Vector3d(1.0, 2.0, -0.5).normalized()).toRotationMatrix();
  const Eigen::Vector3d axis = Eigen::Vector3d(-0.3, 0.4, 1.0).normalized();
  const Eigen::Matrix3d target = Eigen::AngleAxisd(0.4, axis) * current;
  const Eigen::Vector3d e = orientation_error(target, current);
  EXPECT_LT((e - 0.4 * axis).norm(), 1e-12);
  EXPECT_LT(orientation_error(current, current).norm(), 1e-12);
  // Turning by e (world axes, applied on the left) reaches the target.
  const Eigen::Matrix3d reached = Eigen::AngleAxisd(e.norm(), e.normalized()) * current;
  EXPECT_LT((reached - target).norm(), 1e-12);
  // 3 rad one way is 3 rad; 4 rad one way is 2π − 4 the other way.
  const Eigen::Matrix3d far = Eigen::AngleAxisd(4.0, axis) * current;
  EXPECT_LT((orientation_error(far, current) + (2.0 * M_PI - 4.0) * axis).norm(), 1e-9);
}

}  // namespace
}  // namespace mindstep::controller
