// mindstep-climb: executes the planner's plan of each shipped scene (or a given plan) in closed
// loop with the plant, in-process and deterministic, optionally under emulated real-time misses
// (seeded), and prints, per scene, how many seeds climbed and how the others failed.
//   mindstep-climb                                 every shipped scene, lockstep, one run each
//   mindstep-climb --scene three_stairs --seeds 50 --miss-rate 0.02 --burst-rate 0.002
//   mindstep-climb --scene stair --plan models/plans/stair.yaml
// Exit codes as every mindstep program (common/exit_code.h): 0 when every run climbed, 1 when one
// did not, 2 for a model, scene or plan file that cannot be used, 3 for the command line.

#include <CLI/CLI.hpp>
#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "climb/climb_run.h"
#include "common/exit_code.h"
#include "planner/contact_planner.h"

namespace {

namespace climb = mindstep::climb;
namespace fs = std::filesystem;

struct Args {
  std::string models;
  std::vector<std::string> scenes{"stair",        "stair_close",   "stair_kerb",
                                  "three_stairs", "handrail_step", "handrail_high_step"};
  std::string plan_file;
  int seeds = 1;
  int first_seed = 1;
  int jobs = 2;
  bool verbose = false;
  climb::ClimbOptions options;
};

void add_options(CLI::App& app, Args& args) {
  app.add_option("--models", args.models,
                 "models folder (hrp2/, scenes/); default $MINDSTEP_SOURCE_DIR/models, else "
                 "./models");
  app.add_option("--scene", args.scenes, "scene name(s) under models/scenes")
      ->capture_default_str();
  app.add_option("--plan", args.plan_file,
                 "contact plan file to execute instead of planning "
                 "(one scene only)");
  app.add_option("--seeds", args.seeds, "runs per scene, seeds first-seed ...")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  app.add_option("--first-seed", args.first_seed, "first seed")->capture_default_str();
  app.add_option("--jobs", args.jobs, "runs at a time (threads)")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  app.add_option("--miss-rate", args.options.disturbance.miss_rate,
                 "probability that a step's torque answer misses its step")
      ->check(CLI::Range(0.0, 0.999))
      ->capture_default_str();
  app.add_option("--burst-rate", args.options.disturbance.burst_rate,
                 "probability per step that a burst of misses starts")
      ->check(CLI::Range(0.0, 0.999))
      ->capture_default_str();
  app.add_option("--burst-max-steps", args.options.disturbance.burst_max_steps,
                 "longest burst, steps of 1 ms")
      ->check(CLI::Range(1, 10000))
      ->capture_default_str();
  app.add_option("--ups-per-stall", args.options.ups_per_stall,
                 "up commands the scripted user sends after a stall in 'to way-point'")
      ->check(CLI::Range(0, 1000))
      ->capture_default_str();
  app.add_option("--time-limit", args.options.time_limit, "simulated time limit per run, s")
      ->check(CLI::Range(1.0, 3600.0))
      ->capture_default_str();
  app.add_flag("--verbose", args.verbose, "a line per run, not only failures");
  app.add_flag("--trace", args.options.trace, "a line per FSM event of every run");
  app.add_option("--trace-period", args.options.trace_period,
                 "period of the trace's state lines, s")
      ->check(CLI::Range(0.001, 100.0))
      ->capture_default_str();
}

fs::path models_folder(const Args& args) {
  if (!args.models.empty()) return args.models;
  if (const char* env = std::getenv("MINDSTEP_SOURCE_DIR"); env != nullptr && *env != '\0') {
    return fs::path(env) / "models";
  }
  return "models";
}

struct SceneJob {
  std::string scene;
  mindstep::plans::ContactPlan plan;
};

// The plan of each scene: the given file, or the planner's with its default settings.
std::vector<SceneJob> make_plans(const Args& args, const fs::path& models) {
  std::vector<SceneJob> jobs;
  const mindstep::robot::RobotModel robot = mindstep::robot::load_robot(models / "hrp2/robot.yaml");
  for (const std::string& name : args.scenes) {
    if (!args.plan_file.empty()) {
      jobs.push_back({name, mindstep::plans::load_contact_plan(args.plan_file)});
      continue;
    }
    const mindstep::robot::Scene scene =
        mindstep::robot::load_scene(models / "scenes" / (name + ".yaml"), robot);
    const mindstep::planner::ContactPlanner planner(robot, scene);
    mindstep::planner::PlanningResult r = planner.plan(name);
    std::printf("%s: planned %zu states in %.2f s%s\n", name.c_str(), r.plan.states.size(),
                r.seconds, r.plan.complete ? "" : " (INCOMPLETE: the goal was not reached)");
    jobs.push_back({name, std::move(r.plan)});
  }
  return jobs;
}

struct Run {
  std::size_t job = 0;
  int seed = 0;
  climb::ClimbResult result;
  std::string error;
};

void print_run(const SceneJob& job, const Run& run) {
  const climb::ClimbResult& r = run.result;
  std::printf(
      "  %s seed %d: %s at t = %.2f s, state %d (%s%s), %d stalls, %d commands, %d "
      "missed steps, %d ticks without dampers%s%s\n",
      job.scene.c_str(), run.seed, climb::to_string(r.outcome), r.time, r.target_state,
      r.phase.c_str(), r.stalled ? ", stalled" : "", r.stalls, r.commands, r.missed, r.relaxed,
      r.detail.empty() ? "" : ": ", r.detail.c_str());
  if (!run.error.empty())
    std::printf("  %s seed %d: error: %s\n", job.scene.c_str(), run.seed, run.error.c_str());
}

int run_all(const Args& args, const fs::path& models, const std::vector<SceneJob>& jobs) {
  std::vector<Run> runs;
  for (std::size_t j = 0; j < jobs.size(); ++j) {
    for (int s = 0; s < args.seeds; ++s) runs.push_back({j, args.first_seed + s, {}, {}});
  }
  std::atomic<std::size_t> next{0};
  std::mutex print;
  const auto worker = [&] {
    for (std::size_t i = next++; i < runs.size(); i = next++) {
      Run& run = runs[i];
      climb::ClimbOptions options = args.options;
      options.disturbance.seed = static_cast<std::uint64_t>(run.seed);
      options.trace_label = jobs[run.job].scene + " seed " + std::to_string(run.seed) + ":";
      try {
        climb::ClosedLoop loop(models, jobs[run.job].scene, jobs[run.job].plan);
        run.result = climb::run_climb(loop, options);
      } catch (const std::exception& e) {
        run.result.outcome = climb::ClimbOutcome::TimedOut;
        run.error = e.what();
      }
      if (args.verbose || run.result.outcome != climb::ClimbOutcome::Climbed ||
          !run.error.empty()) {
        const std::lock_guard<std::mutex> lock(print);
        print_run(jobs[run.job], run);
      }
    }
  };
  std::vector<std::thread> threads;
  for (int t = 0; t < std::min<int>(args.jobs, static_cast<int>(runs.size())); ++t) {
    threads.emplace_back(worker);
  }
  for (std::thread& t : threads) t.join();

  bool all = true;
  std::printf("\n%-20s %8s  %s\n", "scene", "climbed", "failures by outcome");
  for (std::size_t j = 0; j < jobs.size(); ++j) {
    int climbed = 0, total = 0;
    std::map<std::string, std::string> failed;  // outcome -> seeds
    for (const Run& run : runs) {
      if (run.job != j) continue;
      ++total;
      if (run.result.outcome == climb::ClimbOutcome::Climbed && run.error.empty()) {
        ++climbed;
        continue;
      }
      std::string& seeds =
          failed[run.error.empty() ? climb::to_string(run.result.outcome) : "error"];
      seeds += (seeds.empty() ? "" : " ") + std::to_string(run.seed);
    }
    std::string failures;
    for (const auto& [outcome, seeds] : failed) failures += outcome + " (seeds " + seeds + ")  ";
    std::printf("%-20s %4d/%-3d  %s\n", jobs[j].scene.c_str(), climbed, total, failures.c_str());
    all = all && climbed == total;
  }
  return all ? mindstep::common::kExitOk : mindstep::common::kExitRuntime;
}

}  // namespace

int main(int argc, char** argv) {
  namespace common = mindstep::common;
  CLI::App app{
      "Climb each scene's plan in closed loop with the plant (lockstep, optional "
      "emulated real-time misses) and report how many seeds climbed"};
  Args args;
  add_options(app, args);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return common::usage_exit_code(app.exit(e));
  }
  if (!args.plan_file.empty() && args.scenes.size() != 1) {
    std::cerr << "mindstep-climb: --plan needs exactly one --scene (got " << args.scenes.size()
              << ")\n";
    return common::kExitUsage;
  }
  const fs::path models = models_folder(args);
  std::vector<SceneJob> jobs;
  try {
    jobs = make_plans(args, models);
  } catch (const std::exception& e) {
    std::cerr << "mindstep-climb: " << e.what() << "\n";
    return common::kExitBadInput;
  }
  return run_all(args, models, jobs);
}
