// BaseOrientationTask: on H = 0 its minimiser on the base's angular acceleration is
// k_p e − k_d ω for a base turned by a known rotation away from its target.

#include "controller/tasks/base_orientation_task.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

namespace mindstep::controller {
namespace {

TEST(BaseOrientationTask, MinimiserTurnsTheBaseBackToItsTarget) {
  QpLayout layout;
  layout.n = 2;
  layout.nv = 8;
  dynamics::FloatingBaseState state = dynamics::FloatingBaseState::zero(2);
  const Eigen::Vector3d axis = Eigen::Vector3d(0.2, -1.0, 0.3).normalized();
  const Eigen::Matrix3d target =
      Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  // Base turned 0.25 rad about `axis` from the target; a quaternion of norm 2 (update() only
  // requires a normalisable one).
  state.base_orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.25, axis) * target);
  state.base_orientation.coeffs() *= 2.0;
  state.base_angular_velocity = Eigen::Vector3d(0.1, 0.2, -0.3);
  QpStorage qp(8, 6, 0);
  qp.reset(layout);
  const double error = BaseOrientationTask(10.0, 100.0, 20.0).add(layout, state, target, qp);
  EXPECT_NEAR(error, 0.25, 1e-12);
  const Eigen::Vector3d minimiser = -qp.g.segment<3>(3) / 10.0;
  const Eigen::Vector3d expected = 100.0 * (-0.25 * axis) - 20.0 * state.base_angular_velocity;
  EXPECT_LT((minimiser - expected).norm(), 1e-10);
  EXPECT_TRUE((qp.H.diagonal().segment<3>(3).array() == 10.0).all());
  EXPECT_DOUBLE_EQ(qp.H.sum(), 30.0);
  EXPECT_TRUE(qp.g.head<3>().isZero(0.0));
  EXPECT_TRUE(qp.g.tail(2).isZero(0.0));
}

}  // namespace
}  // namespace mindstep::controller
