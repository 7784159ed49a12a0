// MovingLinkTask: its rows are the surface frame's Jacobian (checked against finite differences of
// the surface pose over the joint positions and against Simbody's frame velocity), its target the
// PD acceleration less J̇ nu, and on H = 0 its minimiser meets the rows exactly.

#include "controller/tasks/moving_link_task.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "controller/surface_frame.h"
#include "controller/tasks/orientation_error.h"
#include "qp_term_fixture.h"

namespace mindstep::controller::test {
namespace {

TEST(MovingLinkTask, RowsAreTheSurfaceJacobianByFiniteDifferences) {
  QpTermFixture f;
  const int surface = f.robot_surface("LeftSole");
  ASSERT_GE(surface, 0);
  QpLayout layout;
  layout.n = f.model.num_joints();
  layout.nv = f.model.num_velocities();
  MovingLinkTask task(surface_frames(f.robot, f.model), MovingLinkGains{}, layout.nv);
  QpStorage qp(layout.nx(), 6, 1);
  qp.reset(layout);
  const Eigen::Isometry3d pose = f.surface_pose(surface);
  task.add(layout, f.dynamics, surface, pose.translation(), Eigen::Vector3d::Zero(),
           Eigen::Quaterniond(pose.linear()), qp);
  const Eigen::MatrixXd J = task.rows();

  // Joint columns: central differences of the surface origin and orientation.
  const dynamics::FloatingBaseState at = f.state;
  const double eps = 1e-6;
  int checked = 0;
  for (int j = 0; j < layout.n; ++j) {
    dynamics::FloatingBaseState plus = at, minus = at;
    plus.joint_positions[j] += eps;
    minus.joint_positions[j] -= eps;
    f.set(plus);
    const Eigen::Isometry3d p = f.surface_pose(surface);
    f.set(minus);
    const Eigen::Isometry3d m = f.surface_pose(surface);
    const Eigen::Vector3d linear = (p.translation() - m.translation()) / (2 * eps);
    const Eigen::Vector3d angular = orientation_error(p.linear(), m.linear()) / (2 * eps);
    EXPECT_LT((J.col(6 + j).head<3>() - linear).norm(), 1e-6) << "joint " << j;
    EXPECT_LT((J.col(6 + j).tail<3>() - angular).norm(), 1e-6) << "joint " << j;
    if (J.col(6 + j).norm() > 1e-3) ++checked;
  }
  EXPECT_EQ(checked, 6);  // the six joints of the left leg move the left sole
  f.set(at);
  const Eigen::Matrix<double, 6, 1> v = f.model.frame_velocity(
      f.model.link_index(f.robot.surfaces[static_cast<std::size_t>(surface)].frame),
      f.robot.surfaces[static_cast<std::size_t>(surface)].pose.translation());
  EXPECT_LT((J * f.dynamics.nu - v).norm(), 1e-9 * (1.0 + v.norm()));
}

TEST(MovingLinkTask, TargetIsThePdAccelerationLessTheBias) {
  QpTermFixture f;
  const int surface = f.robot_surface("RightSole");
  QpLayout layout;
  layout.n = f.model.num_joints();
  layout.nv = f.model.num_velocities();
  MovingLinkGains gains;
  gains.weight = 500.0;
  gains.position_kp = 90.0;
  gains.position_kd = 18.0;
  gains.orientation_kp = 70.0;
  gains.orientation_kd = 14.0;
  MovingLinkTask task(surface_frames(f.robot, f.model), gains, layout.nv);
  QpStorage qp(layout.nx(), 6, 1);
  qp.reset(layout);
  const Eigen::Isometry3d pose = f.surface_pose(surface);
  const Eigen::Vector3d offset(0.03, 0.0, 0.04);
  const Eigen::Vector3d axis = Eigen::Vector3d(0.0, 1.0, 0.0);
  const Eigen::Quaterniond orientation(Eigen::AngleAxisd(0.2, axis) * pose.linear());
  const Eigen::Vector3d target_velocity(0.1, 0.0, 0.2);
  const MovingLinkTask::Errors errors = task.add(
      layout, f.dynamics, surface, pose.translation() + offset, target_velocity, orientation, qp);
  EXPECT_NEAR(errors.position, offset.norm(), 1e-12);
  EXPECT_NEAR(errors.orientation, 0.2, 1e-9);
  const robot::ContactSurface& s = f.robot.surfaces[static_cast<std::size_t>(surface)];
  const int link = f.model.link_index(s.frame);
  const Eigen::Matrix<double, 6, 1> v = f.model.frame_velocity(link, s.pose.translation());
  const Eigen::Matrix<double, 6, 1> bias =
      f.model.frame_bias_acceleration(link, s.pose.translation());
  Eigen::Matrix<double, 6, 1> expected;
  expected.head<3>() = 90.0 * offset + 18.0 * (target_velocity - v.head<3>()) - bias.head<3>();
  expected.tail<3>() = 70.0 * 0.2 * axis - 14.0 * v.tail<3>() - bias.tail<3>();
  EXPECT_LT((task.target() - expected).norm(), 1e-8);
  // On H = 0 plus a small regularisation, the minimiser tracks the commanded acceleration.
  qp.H.topLeftCorner(layout.nv, layout.nv).diagonal().array() += 1e-9;
  const Eigen::VectorXd nudot =
      qp.H.topLeftCorner(layout.nv, layout.nv).ldlt().solve(-qp.g.head(layout.nv));
  EXPECT_LT((task.rows() * nudot - expected).norm(), 1e-4 * expected.norm());
}

}  // namespace
}  // namespace mindstep::controller::test
