// Planning time of whole contact plans (paper: 2.7 s for the stair on a Xeon E5-2687W; issue
// goal: <= 0.3 s here). One ContactPlanner::plan() per iteration, the planner built once.
// Counters: complete (1/0), transitions, explored states, posture-generator calls and how many of
// them were infeasible or CoM-lead re-solves, and the mean time per posture-generator call.
// BM_StairNumericJacobians: the stair with finite-difference instead of analytic Jacobians.
// BM_HandrailHighStep: the 0.56 m step the legs cannot climb alone, the planner finding the palm
// on the rail; BM_HandrailHighStepSolesOnly: the same search restricted to the soles (not
// complete: it spends its whole budget).
#include <benchmark/benchmark.h>

#include <filesystem>
#include <limits>
#include <string>

#include "planner/contact_planner.h"

namespace {

using mindstep::planner::ContactPlanner;
using mindstep::planner::ContactState;

std::filesystem::path source_dir() { return MINDSTEP_PLANNER_BENCH_SOURCE_DIR; }

void run(benchmark::State& state, const std::string& scene_name, bool palm_on_rail = false,
         bool analytic = true, bool soles_only = false) {
  const auto model = mindstep::robot::load_robot(source_dir() / "models/hrp2/robot.yaml");
  const auto scene =
      mindstep::robot::load_scene(source_dir() / ("models/scenes/" + scene_name + ".yaml"), model);
  mindstep::planner::ContactPlannerConfig config;
  config.posture.analytic_jacobians = analytic;
  if (soles_only) config.robot_surfaces = {"LeftSole", "RightSole"};
  const ContactPlanner planner(model, scene, config);
  ContactState goal = planner.scene_goal();
  if (palm_on_rail) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    goal.contacts.push_back({"LeftPalm", "rail_top", {nan, nan}, nan});
  }
  mindstep::planner::PlanningResult result;
  for (auto _ : state) {
    result = planner.plan(planner.scene_initial_state(), planner.scene_posture(), goal, scene_name);
    benchmark::DoNotOptimize(result.plan.states.data());
  }
  state.counters["complete"] = result.plan.complete ? 1.0 : 0.0;
  state.counters["transitions"] = static_cast<double>(result.plan.states.size()) - 1.0;
  state.counters["explored"] = result.explored;
  state.counters["pg_calls"] = result.posture_calls;
  state.counters["pg_infeasible"] = result.infeasible;
  state.counters["pg_com_lead"] = result.led;
  state.counters["s_per_pg_call"] = result.seconds / std::max(1, result.posture_calls);
}

void BM_Stair(benchmark::State& s) { run(s, "stair"); }
// The same search with finite-difference Jacobians of the contact and equilibrium residuals
// (what the generator did before the analytic ones): the speed-up of chain_jacobian.h.
void BM_StairNumericJacobians(benchmark::State& s) { run(s, "stair", false, false); }
void BM_ThreeStairs(benchmark::State& s) { run(s, "three_stairs"); }
void BM_HandrailStepPalmOnRail(benchmark::State& s) { run(s, "handrail_step", true); }
void BM_HandrailStepLegsOnly(benchmark::State& s) { run(s, "handrail_step"); }
void BM_HandrailHighStep(benchmark::State& s) { run(s, "handrail_high_step"); }
void BM_HandrailHighStepSolesOnly(benchmark::State& s) {
  run(s, "handrail_high_step", false, true, true);
}

BENCHMARK(BM_Stair)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_StairNumericJacobians)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_ThreeStairs)->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK(BM_HandrailStepPalmOnRail)->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK(BM_HandrailStepLegsOnly)->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK(BM_HandrailHighStep)->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK(BM_HandrailHighStepSolesOnly)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
