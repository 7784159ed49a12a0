// The controller in closed loop with the Simbody plant, in-process (one control tick per 1-kHz
// plant step): the stair climb of paper §5 on the hand-written Figure 5 plan, standing under
// pushes, and the controller's answers to bad input.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "closed_loop.h"

namespace mindstep::controller::test {
namespace {

using ::testing::HasSubstr;

// Runs until the FSM is done and 2 s more (or max_seconds of simulated time, or a fall).
void run_plan(ClosedLoop& loop, double max_seconds, double& done_time,
              double& max_waypoint_tracking) {
  done_time = -1.0;
  max_waypoint_tracking = 0.0;
  const int max_steps = static_cast<int>(max_seconds / loop.sim.config().time_step);
  for (int k = 0; k < max_steps; ++k) {
    loop.step();
    if (loop.out.fsm.phase == FsmPhase::MoveToWaypoint) {
      max_waypoint_tracking = std::max(max_waypoint_tracking, loop.out.qp.moving_position_error);
    }
    if (loop.out.fsm.phase == FsmPhase::Done && done_time < 0.0) done_time = loop.sim.state().time;
    if (done_time >= 0.0 && loop.sim.state().time > done_time + 2.0) break;
    if (loop.sim.robot().center_of_mass().z() < 0.5) break;  // fallen
  }
}

TEST(StairClimbTest, ClimbsTheStairWithTheDefaultWaypoint) {
  ClosedLoop loop("stair", "stair.yaml");
  loop.controller.check_initial_state(loop.sim.state().robot);
  double done_time = 0.0, tracking = 0.0;
  run_plan(loop, 40.0, done_time, tracking);

  ASSERT_EQ(loop.out.fsm.phase, FsmPhase::Done)
      << "stopped in " << fsm_phase_name(loop.out.fsm.phase) << " at t = " << loop.sim.state().time;
  EXPECT_EQ(loop.failures, 0);
  // Both soles on the step top: at its height, flat, loaded, inside its rectangle.
  const Eigen::Isometry3d step_top = loop.scene.surface_in_world("step_top");
  const robot::ContactSurface& top = *robot::find_surface(loop.scene.surfaces, "step_top");
  double support_min_x = std::numeric_limits<double>::infinity(), support_max_x = -support_min_x;
  double support_min_y = support_min_x, support_max_y = -support_min_x;
  double total_normal = 0.0;
  for (const char* sole : {"LeftSole", "RightSole"}) {
    const Eigen::Isometry3d pose = surface_pose(loop.sim, loop.robot, sole);
    const Eigen::Vector3d local = step_top.inverse() * pose.translation();
    // Within 1 cm and 0.08 rad of lying flat: the last sole can settle on with a slight roll.
    EXPECT_NEAR(local.z(), 0.0, 0.01) << sole;
    EXPECT_LT(std::abs(local.x()) + loop.robot.surface(sole).half_x, top.half_x + 1e-3) << sole;
    EXPECT_LT(std::abs(local.y()), top.half_y) << sole;
    EXPECT_GT(-pose.linear().col(2).z(), std::cos(0.08)) << sole << " not flat";
    for (const auto& c : loop.sim.state().contacts) {
      if (c.name == sole) {
        EXPECT_TRUE(c.in_contact) << sole;
        total_normal += c.force.z();
      }
    }
    support_min_x = std::min(support_min_x, pose.translation().x() - 0.1);
    support_max_x = std::max(support_max_x, pose.translation().x() + 0.1);
    support_min_y = std::min(support_min_y, pose.translation().y() - 0.06);
    support_max_y = std::max(support_max_y, pose.translation().y() + 0.06);
  }
  // The step carries the robot: the soles' normal forces balance the weight (quasi-static).
  const double weight = loop.sim.robot().total_mass() * 9.81;
  EXPECT_NEAR(total_normal, weight, 0.05 * weight);
  // CoM over the support rectangle of the two soles (shrunk by 1.5 cm from the 0.23 x 0.14 m
  // soles).
  const Eigen::Vector3d com = loop.sim.robot().center_of_mass();
  EXPECT_GT(com.x(), support_min_x);
  EXPECT_LT(com.x(), support_max_x);
  EXPECT_GT(com.y(), support_min_y);
  EXPECT_LT(com.y(), support_max_y);
  EXPECT_GT(com.z(), 0.15 + 0.7);  // standing on the step, not crouched or fallen
  // Penetration of the compliant contact stays below 1.5 cm (static share: ~2 mm).
  EXPECT_LT(loop.max_penetration, 0.015);
  // The swing sole follows its shaped way-point reference within 4 cm ("to way-point").
  EXPECT_LT(tracking, 0.04);
  std::printf(
      "stair climb: done at %.2f s, max penetration %.4f m, max base tilt %.3f rad, "
      "way-point tracking error max %.4f m, max QP iterations %d, max tick %.0f us\n",
      done_time, loop.max_penetration, loop.max_tilt, tracking, loop.max_iterations,
      loop.max_tick_time * 1e6);
}

TEST(StairClimbTest, APlanThatDoesNotStartWhereTheRobotIsIsRefused) {
  ClosedLoop loop("stair", "stair.yaml");
  dynamics::FloatingBaseState moved = loop.sim.state().robot;
  moved.base_position.x() += 0.2;
  try {
    loop.controller.check_initial_state(moved);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("states[0]"));
    EXPECT_THAT(e.what(), HasSubstr("LeftSole"));
    EXPECT_THAT(e.what(), HasSubstr("does not start where the robot is"));
  }
}

TEST(StairClimbTest, ANanInTheStateHoldsTheLastTorque) {
  ClosedLoop loop("stair", "stair.yaml");
  for (int k = 0; k < 200; ++k) loop.step();
  ASSERT_EQ(loop.out.status, ControllerStatus::kOk);
  const Eigen::VectorXd last = loop.out.qp.torque;
  const int phase_before = static_cast<int>(loop.out.fsm.phase);
  loop.in.state.joint_positions[3] = std::numeric_limits<double>::quiet_NaN();
  loop.controller.update(loop.in, loop.out);
  EXPECT_EQ(loop.out.status, ControllerStatus::kInvalidState);
  EXPECT_TRUE(loop.out.qp.holding);
  EXPECT_EQ((loop.out.qp.torque - last).norm(), 0.0);
  EXPECT_EQ(static_cast<int>(loop.out.fsm.phase), phase_before);
  // The next good state is controlled again.
  loop.step();
  EXPECT_EQ(loop.out.status, ControllerStatus::kOk);
}

}  // namespace
}  // namespace mindstep::controller::test
