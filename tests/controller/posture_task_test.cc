// PostureTask: alone (on H = 0), its minimiser on the joint accelerations is the PD law
// k_p (q* − q) − k_d q̇, and it leaves the base rows alone.

#include "controller/tasks/posture_task.h"

#include <gtest/gtest.h>

#include <random>

namespace mindstep::controller {
namespace {

TEST(PostureTask, MinimiserIsThePdAccelerationOfEveryJoint) {
  QpLayout layout;
  layout.n = 5;
  layout.nv = 11;
  layout.nc = 0;
  std::mt19937 rng(17);
  std::normal_distribution<double> n01(0.0, 1.0);
  dynamics::FloatingBaseState state = dynamics::FloatingBaseState::zero(5);
  Eigen::VectorXd target(5);
  for (int j = 0; j < 5; ++j) {
    state.joint_positions[j] = n01(rng);
    state.joint_velocities[j] = n01(rng);
    target[j] = n01(rng);
  }
  QpStorage qp(11, 6, 0);
  qp.reset(layout);
  qp.H.diagonal().head(6).setConstant(1.0);  // another term on the base
  PostureTask(2.5, 40.0, 12.0).add(layout, state, target, qp);
  EXPECT_TRUE(qp.g.head(6).isZero(0.0));
  EXPECT_TRUE((qp.H.diagonal().head(6).array() == 1.0).all());
  for (int j = 0; j < 5; ++j) {
    EXPECT_DOUBLE_EQ(qp.H(6 + j, 6 + j), 2.5);
    const double minimiser = -qp.g[6 + j] / qp.H(6 + j, 6 + j);
    EXPECT_NEAR(minimiser,
                40.0 * (target[j] - state.joint_positions[j]) - 12.0 * state.joint_velocities[j],
                1e-12 * (1.0 + std::abs(minimiser)));
  }
  EXPECT_DOUBLE_EQ(qp.H.topLeftCorner(11, 11).sum() - qp.H.diagonal().sum(), 0.0);
}

}  // namespace
}  // namespace mindstep::controller
