// Every shipped scene the controller climbs, as a user runs it: the planner's own plan (default
// settings), executed in lockstep with the plant (tools/climb), judged by the plan's final state
// (every final contact on its placement, loaded, the robot standing 1 s after Done), and, for
// the plain stairs, also under emulated real-time misses (2 % of the steps, and 0.2 % bursts of
// up to 15 ms). `mindstep-climb --seeds 50` runs the full seed sets; the README gives the rates.
// three_stairs and handrail_high_step do not climb yet (issue 13).

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "climb/climb_run.h"
#include "closed_loop.h"
#include "planner/contact_planner.h"

namespace mindstep::controller::test {
namespace {

plans::ContactPlan plan_scene(const std::string& name) {
  const robot::RobotModel model = robot::load_robot(ClosedLoop::models() / "hrp2/robot.yaml");
  const robot::Scene scene =
      robot::load_scene(ClosedLoop::models() / "scenes" / (name + ".yaml"), model);
  return planner::ContactPlanner(model, scene).plan(name).plan;
}

climb::ClimbResult climb_scene(const std::string& name, const plans::ContactPlan& plan,
                               const climb::ClimbOptions& options) {
  ClosedLoop loop(name, plan);
  const climb::ClimbResult r = climb::run_climb(loop, options);
  std::printf("%s seed %llu: %s at t = %.2f s, state %d, %d stalls, %d missed steps%s%s\n",
              name.c_str(), static_cast<unsigned long long>(options.disturbance.seed),
              climb::to_string(r.outcome), r.time, r.target_state, r.stalls, r.missed,
              r.detail.empty() ? "" : ": ", r.detail.c_str());
  return r;
}

class SceneClimb : public ::testing::TestWithParam<const char*> {};

TEST_P(SceneClimb, ThePlannersPlanIsClimbedToItsFinalContactsInLockstep) {
  const std::string name = GetParam();
  const plans::ContactPlan plan = plan_scene(name);
  ASSERT_TRUE(plan.complete) << name;
  const climb::ClimbResult r = climb_scene(name, plan, {});
  EXPECT_EQ(r.outcome, climb::ClimbOutcome::Climbed) << name << ": " << r.detail;
  EXPECT_EQ(r.failures, 0) << name;
  EXPECT_LT(r.max_penetration, 0.015) << name;
}

INSTANTIATE_TEST_SUITE_P(ShippedScenes, SceneClimb,
                         ::testing::Values("stair", "stair_close", "stair_kerb", "handrail_step"));

TEST(SceneClimbRealTime, PlainStairsClimbUnderEmulatedMissesAndBursts) {
  for (const char* name : {"stair", "stair_close"}) {
    const plans::ContactPlan plan = plan_scene(name);
    for (std::uint64_t seed = 1; seed <= 2; ++seed) {
      climb::ClimbOptions options;
      options.disturbance.miss_rate = 0.02;
      options.disturbance.burst_rate = 0.002;
      options.disturbance.burst_max_steps = 15;
      options.disturbance.seed = seed;
      const climb::ClimbResult r = climb_scene(name, plan, options);
      EXPECT_EQ(r.outcome, climb::ClimbOutcome::Climbed) << name << " seed " << seed;
      EXPECT_GT(r.missed, 100) << "the disturbance did not act";
    }
  }
}

}  // namespace
}  // namespace mindstep::controller::test
