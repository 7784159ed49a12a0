// One PostureGenerator::solve() per iteration, from half-sitting, for each test contact state,
// with the generator's defaults and with the contact search's settings.
// Counters: feasible (1/0), solver iterations, worst contact position error (m).
#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>
#include <vector>

#include "planner/contact_planner.h"
#include "planner/posture_generator.h"

namespace {

using mindstep::planner::Contact;

std::filesystem::path source_dir() { return MINDSTEP_PLANNER_BENCH_SOURCE_DIR; }

void run(benchmark::State& state, const std::string& scene_name,
         const std::vector<Contact>& contacts,
         const mindstep::planner::PostureGeneratorConfig& config = {}) {
  const auto model = mindstep::robot::load_robot(source_dir() / "models/hrp2/robot.yaml");
  const auto scene =
      mindstep::robot::load_scene(source_dir() / ("models/scenes/" + scene_name + ".yaml"), model);
  const mindstep::planner::PostureGenerator generator(model, scene, config);
  mindstep::planner::PostureResult result;
  for (auto _ : state) {
    result = generator.solve(contacts);
    benchmark::DoNotOptimize(result.posture.joints.data());
  }
  state.counters["feasible"] = result.feasible ? 1.0 : 0.0;
  state.counters["iterations"] = result.iterations;
  state.counters["contact_err_m"] = result.residuals.contact_position;
}

void BM_DoubleSupportFlat(benchmark::State& s) {
  run(s, "flat_ground",
      {{"LeftSole", "floor_top", {0.0195, 0.095}, 0.0},
       {"RightSole", "floor_top", {0.0195, -0.095}, 0.0}});
}
void BM_RightFootOnStair(benchmark::State& s) {
  run(s, "stair",
      {{"LeftSole", "floor_top", {0.0195, 0.095}, 0.0},
       {"RightSole", "step_top", {-0.12, -0.095}, 0.0}});
}
void BM_SingleSupport(benchmark::State& s) {
  run(s, "flat_ground", {{"LeftSole", "floor_top", {0.0195, 0.095}, 0.0}});
}
void BM_Unreachable(benchmark::State& s) {
  run(s, "flat_ground",
      {{"LeftSole", "floor_top", {0.0, 0.095}, 0.0},
       {"RightSole", "floor_top", {1.5, -0.095}, 0.0}});
}
void BM_PalmOnHandrail(benchmark::State& s) {
  run(s, "handrail_step",
      {{"LeftSole", "floor_top", {0.0195, 0.095}, 0.0},
       {"RightSole", "floor_top", {0.0195, -0.095}, 0.0},
       {"LeftPalm", "rail_top", {-0.3, 0.0}, 3.141592653589793}});
}

// The same states with the contact search's settings (ContactPlannerConfig::posture: softer
// contact weights, stop at the first feasible stage, looser cost tolerance, forward differences).
void BM_RightFootOnStairSearchSettings(benchmark::State& s) {
  run(s, "stair",
      {{"LeftSole", "floor_top", {0.0195, 0.095}, 0.0},
       {"RightSole", "step_top", {-0.12, -0.095}, 0.0}},
      mindstep::planner::ContactPlannerConfig::search_posture_defaults());
}
void BM_SingleSupportSearchSettings(benchmark::State& s) {
  run(s, "flat_ground", {{"LeftSole", "floor_top", {0.0195, 0.095}, 0.0}},
      mindstep::planner::ContactPlannerConfig::search_posture_defaults());
}
void BM_PalmOnHandrailSearchSettings(benchmark::State& s) {
  run(s, "handrail_step",
      {{"LeftSole", "floor_top", {0.0195, 0.095}, 0.0},
       {"RightSole", "floor_top", {0.0195, -0.095}, 0.0},
       {"LeftPalm", "rail_top", {-0.3, 0.0}, 3.141592653589793}},
      mindstep::planner::ContactPlannerConfig::search_posture_defaults());
}

BENCHMARK(BM_DoubleSupportFlat)->Unit(benchmark::kMillisecond)->Iterations(5);
BENCHMARK(BM_RightFootOnStair)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_SingleSupport)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_Unreachable)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_PalmOnHandrail)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_RightFootOnStairSearchSettings)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_SingleSupportSearchSettings)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_PalmOnHandrailSearchSettings)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
