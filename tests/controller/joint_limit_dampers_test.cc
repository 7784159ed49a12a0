// JointLimitDampers: inside the influence zone the bound makes q̇ + Δt q̈ exactly the damper's
// velocity; outside it the joint is free; the bound is clipped; the base is always free.

#include "controller/constraints/joint_limit_dampers.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace mindstep::controller {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct DamperCase {
  JointLimitDamperParameters params;
  QpLayout layout;
  dynamics::FloatingBaseState state = dynamics::FloatingBaseState::zero(4);
  DamperCase() {
    params.time_step = 2e-3;
    params.influence_distance = 0.2;
    params.safety_distance = 0.02;
    params.gain = 0.4;
    params.max_acceleration = 300.0;
    layout.n = 4;
    layout.nv = 10;
  }
};

TEST(JointLimitDampers, BoundsGiveTheDamperVelocityInsideTheZoneOnly) {
  DamperCase k;
  const Eigen::VectorXd lower = Eigen::Vector4d(-1.0, -1.0, -1.0, -kInf);
  const Eigen::VectorXd upper = Eigen::Vector4d(1.0, 1.0, 1.0, kInf);
  JointLimitDampers dampers(lower, upper, k.params);
  // Joint 0 mid-range; 1 0.1 from its lower limit, approaching; 2 0.05 from its upper limit;
  // 3 continuous.
  k.state.joint_positions = Eigen::Vector4d(0.0, -0.9, 0.95, 40.0);
  k.state.joint_velocities = Eigen::Vector4d(3.0, -0.2, 0.1, -5.0);
  QpStorage qp(10, 6, 0);
  dampers.assemble_bounds(k.layout, k.state, qp);
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(qp.x_lower[i], -kInf);
    EXPECT_EQ(qp.x_upper[i], kInf);
  }
  EXPECT_EQ(qp.x_lower[6], -kInf);
  EXPECT_EQ(qp.x_upper[6], kInf);
  // q̇ + Δt q̈_min = −ξ (d − d_s) / (d_i − d_s) with d = 0.1.
  EXPECT_NEAR(-0.2 + 2e-3 * qp.x_lower[7], -0.4 * (0.1 - 0.02) / (0.2 - 0.02), 1e-12);
  EXPECT_EQ(qp.x_upper[7], kInf);
  EXPECT_NEAR(0.1 + 2e-3 * qp.x_upper[8], 0.4 * (0.05 - 0.02) / (0.2 - 0.02), 1e-12);
  EXPECT_EQ(qp.x_lower[8], -kInf);
  EXPECT_EQ(qp.x_lower[9], -kInf);
  EXPECT_EQ(qp.x_upper[9], kInf);
}

TEST(JointLimitDampers, FastApproachIsClippedAndANarrowRangeMeetsInTheMiddle) {
  DamperCase k;
  const Eigen::VectorXd lower = Eigen::Vector4d(-1.0, -0.01, -1.0, -1.0);
  const Eigen::VectorXd upper = Eigen::Vector4d(1.0, 0.01, 1.0, 1.0);
  JointLimitDampers dampers(lower, upper, k.params);
  // Joint 0 rushes at its lower limit (unclipped it would ask 2.8e3 rad/s²); joint 1's range is
  // narrower than 2 d_s, so its lower bound would exceed its upper one.
  k.state.joint_positions = Eigen::Vector4d(-0.95, 0.0, 0.0, 0.0);
  k.state.joint_velocities = Eigen::Vector4d(-6.0, 0.0, 0.0, 0.0);
  QpStorage qp(10, 6, 0);
  dampers.assemble_bounds(k.layout, k.state, qp);
  EXPECT_EQ(qp.x_lower[6], 300.0);
  const double lo = std::clamp((-0.4 * (0.01 - 0.02) / 0.18) / 2e-3, -300.0, 300.0);
  const double hi = std::clamp((0.4 * (0.01 - 0.02) / 0.18) / 2e-3, -300.0, 300.0);
  ASSERT_GT(lo, hi);
  EXPECT_DOUBLE_EQ(qp.x_lower[7], 0.5 * (lo + hi));
  EXPECT_DOUBLE_EQ(qp.x_upper[7], 0.5 * (lo + hi));
}

}  // namespace
}  // namespace mindstep::controller
