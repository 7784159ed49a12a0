// The controller executes the multi-contact planner's own stair plan (issue: planner §6), in
// closed loop with the plant in-process, as it does the hand-written Figure 5 plan: the plan is
// made here by the planner with its default settings, then climbed with the default way-point and
// with a raised one (brain "up" commands during the first foot move).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "closed_loop.h"
#include "planner/contact_planner.h"
#include "robot/robot_model.h"
#include "robot/scene.h"
#include "support/shared_data.h"

namespace mindstep::controller::test {
namespace {

const plans::ContactPlan& planned_stair() {
  static const plans::ContactPlan plan = [] {
    const auto models = mindstep::test::source_dir() / "models";
    const robot::RobotModel model = robot::load_robot(models / "hrp2/robot.yaml");
    const robot::Scene scene = robot::load_scene(models / "scenes/stair.yaml", model);
    const planner::ContactPlanner planner(model, scene);
    return planner.plan("planned_stair").plan;
  }();
  return plan;
}

// Runs the plan with `ups` up commands at 128 Hz during the first "Move contact link"; returns
// whether the FSM got to Done without a fall.
bool climb(int ups, ClosedLoop& loop) {
  int applied = 0;
  for (int k = 0; k < 40000; ++k) {
    const bool moving =
        loop.out.fsm.target_state == 2 && loop.out.fsm.phase == FsmPhase::MoveToWaypoint;
    loop.step(moving && k % 8 == 0 && applied < ups ? +1 : 0);
    if (loop.out.fsm.command == CommandResult::Applied) ++applied;
    if (loop.out.fsm.phase == FsmPhase::Done) break;
    if (loop.sim.robot().center_of_mass().z() < 0.5) return false;  // fallen
  }
  // Hold the final double support 1 s.
  for (int k = 0; k < 1000; ++k) loop.step();
  std::printf("planner's stair plan, %d up commands: %s at t = %.2f s, CoM (%.3f, %.3f, %.3f)\n",
              ups, fsm_phase_name(loop.out.fsm.phase), loop.sim.state().time,
              loop.sim.robot().center_of_mass().x(), loop.sim.robot().center_of_mass().y(),
              loop.sim.robot().center_of_mass().z());
  return loop.out.fsm.phase == FsmPhase::Done && loop.sim.robot().center_of_mass().z() > 0.85;
}

TEST(PlannedStairClimbTest, TheControllerClimbsThePlannersStairPlan) {
  const plans::ContactPlan& plan = planned_stair();
  ASSERT_TRUE(plan.complete);
  ASSERT_EQ(plan.states.size(), 5u);  // Figure 5: remove, add, remove, add
  for (const int ups : {0, 12}) {
    ClosedLoop loop("stair", plan);
    loop.controller.check_initial_state(loop.sim.state().robot);
    ASSERT_TRUE(climb(ups, loop)) << ups << " up commands";
    EXPECT_EQ(loop.failures, 0) << ups << " up commands";
    // Both soles at rest on the step top at their planned placements, carrying the weight.
    const robot::Scene& scene = loop.scene;
    double normal = 0.0;
    for (const plans::ContactPlacement& c : plan.states.back().contacts) {
      const Eigen::Isometry3d planned = plans::placement_pose(scene, c);
      const Eigen::Isometry3d actual = surface_pose(loop.sim, loop.robot, c.robot_surface);
      EXPECT_NEAR(actual.translation().z(), planned.translation().z(), 0.01) << c.robot_surface;
      EXPECT_LT((actual.translation() - planned.translation()).head<2>().norm(), 0.03)
          << c.robot_surface << " off its placement";
      for (const auto& s : loop.sim.state().contacts) {
        if (s.name == c.robot_surface) normal += s.force.z();
      }
    }
    const double weight = loop.sim.robot().total_mass() * 9.81;
    EXPECT_NEAR(normal, weight, 0.05 * weight) << ups << " up commands";
    EXPECT_LT(loop.max_penetration, 0.015);
  }
}

}  // namespace
}  // namespace mindstep::controller::test
