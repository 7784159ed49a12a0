// Figure 9 (paper §5) in closed loop with the plant, in-process, on the scene stair_kerb (a step
// whose front edge carries a kerb 0.04 m taller than the default way-point):
// - without commands, the swing foot stops against the kerb, held off it by the collision
//   velocity damper, short of its way-point: the controller detects and reports the stall, and
//   the step does not complete;
// - a user who answers each stall with "up" commands (c_t = +1 at the decoder's 128 Hz) raises
//   the way-point above the kerb, the foot slides up the face and over, and the climb completes.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "closed_loop.h"

namespace mindstep::controller::test {
namespace {

constexpr double kKerbFace = 0.25;  // m, x of the kerb's front face (stair_kerb.yaml)
constexpr double kKerbTop = 0.29;   // m above the floor
constexpr double kTread = 0.15;     // m, the step top behind the kerb

struct StallRun {
  int stalls = 0;                  // stall reports (FsmOutput::stall_detected)
  double first_stall_time = -1.0;  // s
  Eigen::Vector3d stall_sole = Eigen::Vector3d::Zero();      // left sole at the first stall
  Eigen::Vector3d stall_waypoint = Eigen::Vector3d::Zero();  // the way-point then
  double stall_clearance = 0.0;  // m, FCL distance of the robot to the scene at the first stall
  std::string stall_body;        // scene body nearest the robot then
  bool stalled_at_end = false;
  int applied = 0;
  double max_waypoint_height = 0.0;  // m, highest h commanded (eq. 9)
  bool done = false;
  double done_time = -1.0;
  double end_time = 0.0;
  ClosedLoop* loop = nullptr;
};

// `ups_per_stall`: commands the scripted user sends after each stall report (0: none).
StallRun run(ClosedLoop& loop, int ups_per_stall, double t_end) {
  StallRun r;
  r.loop = &loop;
  int budget = 0;
  for (int k = 0; loop.sim.state().time < t_end; ++k) {
    // Commands only while the foot heads for its way-point: that is the sub-state they steer.
    const bool to_waypoint = loop.out.fsm.phase == FsmPhase::MoveToWaypoint;
    const int command = to_waypoint && k % 8 == 0 && r.applied < budget ? +1 : 0;
    loop.step(command);
    if (loop.out.fsm.command == CommandResult::Applied) {
      ++r.applied;
      r.max_waypoint_height = std::max(r.max_waypoint_height, loop.out.fsm.waypoint_height);
    }
    if (loop.out.fsm.stall_detected) {
      if (r.stalls++ == 0) {
        r.first_stall_time = loop.sim.state().time;
        r.stall_sole = surface_pose(loop.sim, loop.robot, "LeftSole").translation();
        r.stall_waypoint = loop.out.fsm.waypoint;
        r.stall_clearance = loop.out.qp.min_scene_distance;
        r.stall_body = loop.out.qp.scene_closest_body ? *loop.out.qp.scene_closest_body : "";
      }
      if (loop.out.fsm.phase == FsmPhase::MoveToWaypoint) budget = r.applied + ups_per_stall;
    }
    if (loop.out.fsm.phase == FsmPhase::Done && !r.done) {
      r.done = true;
      r.done_time = loop.sim.state().time;
    }
    if (r.done && loop.sim.state().time > r.done_time + 1.0) break;
    if (loop.sim.robot().center_of_mass().z() < 0.5) break;  // fallen
  }
  r.stalled_at_end = loop.out.fsm.stalled;
  r.end_time = loop.sim.state().time;
  std::printf(
      "%d up commands per stall: %d stall report(s), first at t = %.2f s with the left sole at "
      "(%.3f, %.3f) m, way-point (%.3f, %.3f) m, robot %.4f m from '%s'; %d commands applied, "
      "highest way-point h = %.3f m; climb %s at t = %.2f s; max penetration %.4f m, "
      "%d ticks without dampers, %d QP failures\n",
      ups_per_stall, r.stalls, r.first_stall_time, r.stall_sole.x(), r.stall_sole.z(),
      r.stall_waypoint.x(), r.stall_waypoint.z(), r.stall_clearance, r.stall_body.c_str(),
      r.applied, r.max_waypoint_height, r.done ? "done" : "NOT done",
      r.done ? r.done_time : r.end_time, loop.max_penetration, loop.relaxed, loop.failures);
  return r;
}

TEST(Figure9, WithoutCommandsTheFootStallsAgainstTheKerbAndTheStallIsReported) {
  ClosedLoop loop("stair_kerb", "stair_kerb.yaml");
  const StallRun r = run(loop, 0, 12.0);
  EXPECT_FALSE(r.done);
  ASSERT_GE(r.stalls, 1);
  // Still in the first "Move contact link", "to way-point", stalled at the end too.
  EXPECT_EQ(loop.out.fsm.target_state, 2);
  EXPECT_EQ(loop.out.fsm.phase, FsmPhase::MoveToWaypoint);
  EXPECT_TRUE(r.stalled_at_end);
  // Where: the toe (0.115 m ahead of the sole centre) before the kerb face, held off it by the
  // damper, the sole at about the way-point's height (the attraction is horizontal) and below
  // the kerb top, 0.08-0.12 m short of the way-point.
  const double toe = r.stall_sole.x() + 0.115;
  EXPECT_LT(toe, kKerbFace);
  EXPECT_GT(toe, kKerbFace - 0.03);
  EXPECT_NEAR(r.stall_sole.z(), r.stall_waypoint.z(), 0.01);
  EXPECT_LT(r.stall_sole.z(), kKerbTop - 0.03);
  EXPECT_GT(r.stall_waypoint.x() - r.stall_sole.x(), 0.08);
  EXPECT_EQ(r.stall_body, "kerb");
  EXPECT_GT(r.stall_clearance, 0.0);
  // The default way-point of eq. 8: h = 0.10 m above the tread, below the kerb top.
  EXPECT_NEAR(r.stall_waypoint.z(), kTread + loop.controller.config().fsm.waypoint.height, 1e-9);
  // The robot stands meanwhile: no fall, nothing in the scene.
  EXPECT_GT(loop.sim.robot().center_of_mass().z(), 0.78);
  EXPECT_LT(loop.max_penetration, 0.01);  // the soles' compliant contact with the floor
  EXPECT_EQ(r.applied, 0);
}

TEST(Figure9, UpCommandsAfterTheStallLiftTheFootOverTheKerbAndTheClimbCompletes) {
  ClosedLoop loop("stair_kerb", "stair_kerb.yaml");
  constexpr int kUps = 32;  // +0.16 m by eq. 9: h = 0.26 m, the way-point 0.12 m above the kerb
  const StallRun r = run(loop, kUps, 25.0);
  ASSERT_TRUE(r.done) << "the climb did not complete";
  ASSERT_GE(r.stalls, 1);
  EXPECT_NEAR(r.max_waypoint_height,
              loop.controller.config().fsm.waypoint.height +
                  kUps * loop.controller.config().fsm.waypoint.height_step,
              1e-9);
  // Each stall in a "to way-point" is answered, at most once per foot, and every command lands.
  EXPECT_LE(r.stalls, 4);
  EXPECT_EQ(r.applied % kUps, 0);
  EXPECT_GE(r.applied, kUps);
  // Both soles on the tread behind the kerb, flat, at their planned placements; the CoM over them.
  for (const char* sole : {"LeftSole", "RightSole"}) {
    const Eigen::Isometry3d p = surface_pose(loop.sim, loop.robot, sole);
    EXPECT_NEAR(p.translation().z(), kTread, 0.01) << sole;
    EXPECT_GT(p.translation().x() - 0.115, kKerbFace + 0.03 - 0.01) << sole << " heel on the kerb";
    EXPECT_NEAR(p.translation().x(), 0.435, 0.03) << sole;
    EXPECT_GT(std::abs(p.linear()(2, 2)), 0.995) << sole << " not flat";
  }
  // The CoM over the support: inside the rectangle the two 0.23 x 0.14 m soles span.
  const Eigen::Vector3d com = loop.sim.robot().center_of_mass();
  const Eigen::Vector3d left = surface_pose(loop.sim, loop.robot, "LeftSole").translation();
  const Eigen::Vector3d right = surface_pose(loop.sim, loop.robot, "RightSole").translation();
  EXPECT_GT(com.z(), 0.85);
  EXPECT_GT(com.x(), std::min(left.x(), right.x()) - 0.115);
  EXPECT_LT(com.x(), std::max(left.x(), right.x()) + 0.115);
  EXPECT_GT(com.y(), right.y() - 0.07);
  EXPECT_LT(com.y(), left.y() + 0.07);
  EXPECT_LT(loop.max_penetration, 0.015);
  EXPECT_LT(loop.failures, 20);
}

}  // namespace
}  // namespace mindstep::controller::test
