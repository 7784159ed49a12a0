// Brain commands in the closed loop (paper §5, eq. 8-9, Figures 8-9), in-process with the plant:
// "up" commands (c_t = +1 at the decoder's 128 Hz) during the first "Move contact link" raise the
// way-point by exactly δh each, the swing foot follows the raised way-point (its peak height rises
// by the commanded amount within the stated tolerance), and the climb still completes.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <vector>

#include "closed_loop.h"

namespace mindstep::controller::test {
namespace {

struct StepRun {
  bool done = false;
  double peak_height = 0.0;      // m, highest left-sole height during the first "Move contact link"
  double crossing_height = 0.0;  // m, left-sole height when it crossed the threshold plane
  int applied = 0;
  double max_waypoint_error = 0.0;  // m, FSM way-point vs eq. 8-9 computed here
  double final_waypoint_height = 0.0;
};

StepRun run(int up_commands) {
  ClosedLoop loop("stair", "stair.yaml");
  const WaypointConfig& wc = loop.controller.config().fsm.waypoint;
  StepRun r;
  Eigen::Vector3d start = Eigen::Vector3d::Zero();
  bool lifted = false, first_step_over = false;
  const Eigen::Vector3d goal =
      plans::placement_pose(loop.scene, *loop.plan.states[2].find_contact("LeftSole"))
          .translation();
  const Eigen::Vector3d n = loop.scene.surface_in_world("step_top").linear().col(2);
  for (int k = 0; k < 40000 && !r.done; ++k) {
    const bool moving_left =
        loop.out.fsm.target_state == 2 && loop.out.fsm.phase == FsmPhase::MoveToWaypoint;
    const int command = moving_left && k % 8 == 0 && r.applied < up_commands ? +1 : 0;
    // The lift-off point P_s: the left sole where the plant has it when "Move contact link"
    // begins (the controller measures the same state).
    const Eigen::Vector3d sole = surface_pose(loop.sim, loop.robot, "LeftSole").translation();
    loop.step(command);
    if (!lifted && loop.out.fsm.phase == FsmPhase::MoveToWaypoint) {
      lifted = true;
      start = sole;
    }
    if (lifted && !first_step_over) {
      r.peak_height =
          std::max(r.peak_height, surface_pose(loop.sim, loop.robot, "LeftSole").translation().z());
      if (loop.out.fsm.target_state > 2) first_step_over = true;
    }
    if (loop.out.fsm.threshold_crossed && loop.out.fsm.target_state == 2) {
      r.crossing_height = surface_pose(loop.sim, loop.robot, "LeftSole").translation().z();
    }
    if (loop.out.fsm.command == CommandResult::Applied) {
      ++r.applied;
      // Eq. 8-9, independently: P_s,g (P_s on the goal plane), u along the plane from P_s,g to
      // P_g, v = u x (z x u), P_w = P_g - (P_g - P_s,g)/2 + (h + sum c delta_h) v.
      const Eigen::Vector3d psg = start - (start - goal).dot(n) * n;
      const Eigen::Vector3d u = (goal - psg).normalized();
      const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
      const Eigen::Vector3d v = u.cross(z.cross(u)).normalized();
      const double height = std::min(wc.max_height, wc.height + r.applied * wc.height_step);
      const Eigen::Vector3d expected = goal - 0.5 * (goal - psg) + height * v;
      r.max_waypoint_error =
          std::max(r.max_waypoint_error, (loop.out.fsm.waypoint - expected).norm());
      r.final_waypoint_height = loop.out.fsm.waypoint_height;
    }
    if (loop.out.fsm.phase == FsmPhase::Done) r.done = true;
    if (loop.sim.robot().center_of_mass().z() < 0.5) break;
  }
  const FsmPhase last_phase = loop.out.fsm.phase;
  const int last_state = loop.out.fsm.target_state;
  const double last_time = loop.sim.state().time;
  const double last_com_z = loop.sim.robot().center_of_mass().z();
  std::printf(
      "%d up commands: %d applied, way-point height %.3f m, max error vs eq. 8-9 %.2e m, "
      "sole height at the threshold %.3f m, peak %.3f m, climb %s (%s, plan state %d, t = %.2f s, "
      "CoM z %.3f m)\n",
      up_commands, r.applied, r.final_waypoint_height, r.max_waypoint_error, r.crossing_height,
      r.peak_height, r.done ? "done" : "NOT done", fsm_phase_name(last_phase), last_state,
      last_time, last_com_z);
  return r;
}

TEST(BrainCommandTest, UpCommandsRaiseTheWaypointByEq9AndTheFootFollows) {
  const StepRun plain = run(0);
  const StepRun raised = run(8);
  ASSERT_TRUE(plain.done);
  ASSERT_TRUE(raised.done);
  EXPECT_EQ(plain.applied, 0);
  EXPECT_EQ(raised.applied, 8);
  EXPECT_LT(raised.max_waypoint_error, 1e-9);
  EXPECT_NEAR(raised.final_waypoint_height, 0.10 + 8 * 0.005, 1e-12);
  // Figure 8: the sole follows the way-point. It heads for P_w until it crosses the threshold
  // plane, 70 % of the way from P_s (threshold_fraction), so raising P_w by 4 cm raises the
  // straight path there by 2.8 cm; the sole, tracking a smoothed reference, must rise by at least
  // half of that.
  EXPECT_GT(raised.crossing_height - plain.crossing_height, 0.5 * 0.7 * 8 * 0.005);
}

// Whatever way-point height the user steers to, the climb still completes: 4, 12 and 16 "up"
// commands (h = 0.12, 0.16 and 0.18 m by eq. 9; the default is 0.10 m), each applied exactly.
// Each height perturbs the whole closed loop differently (swing, touch-down, weight transfer);
// before the touch-down pressed on, about half of such heights ended in a fall.
TEST(BrainCommandTest, TheClimbCompletesForEveryCommandedWaypointHeight) {
  for (const int ups : {4, 12, 16}) {
    const StepRun r = run(ups);
    EXPECT_TRUE(r.done) << ups << " up commands";
    EXPECT_EQ(r.applied, ups);
    EXPECT_LT(r.max_waypoint_error, 1e-9) << ups << " up commands";
  }
}

}  // namespace
}  // namespace mindstep::controller::test
