// One whole-body QP tick (controller model update + QP assembly + solve + torques) of the 36-DOF
// HRP-2 model in double support on flat ground (paper: 2.661 ms per QP; goal <= 0.25 ms).
// The states are recorded beforehand from the closed loop with the plant (the controller driving
// it), so the solver's warm start sees the same tick-to-tick changes as in operation; the plant's
// step is not timed. Three runs: quiet standing; a CoM shift over the right sole (smoothstep over
// 2 s), whose changing active set is the harder case; standing without the self-collision dampers.
// Reports the mean (Google Benchmark's time), the p99 and max of individually timed ticks, the
// QP's share and its mean iterations.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <numeric>
#include <string>
#include <vector>

#include "bench_support/sample_counters.h"
#include "controller/whole_body_qp.h"
#include "plant/plant_simulation.h"
#include "robot/robot_model.h"
#include "robot/scene.h"

namespace {

using mindstep::controller::ActiveContact;
using mindstep::controller::FsmOutput;
using mindstep::controller::WbcStatus;
using mindstep::controller::WholeBodyQp;
using mindstep::controller::WholeBodyQpOutput;
using mindstep::dynamics::FloatingBaseState;

std::filesystem::path source_dir() {
  if (const char* env = std::getenv("MINDSTEP_SOURCE_DIR"); env != nullptr && *env != '\0') {
    return env;
  }
  return MINDSTEP_CONTROLLER_BENCH_SOURCE_DIR;
}

struct Recording {
  std::vector<FloatingBaseState> states;
  std::vector<FsmOutput> targets;
};

int index_of(const std::vector<mindstep::robot::ContactSurface>& surfaces,
             const std::string& name) {
  for (std::size_t i = 0; i < surfaces.size(); ++i) {
    if (surfaces[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

// Closed loop of `seconds` with the plant; shift = move the CoM target over the right sole.
Recording record(const mindstep::robot::RobotModel& model, const mindstep::robot::Scene& scene,
                 bool shift, double seconds) {
  mindstep::plant::PlantSimulation sim(model, scene);
  WholeBodyQp wbc(model, scene);
  WholeBodyQpOutput out = wbc.make_output();
  mindstep::dynamics::SimbodyRobot probe(model);
  probe.set_state(sim.state().robot);
  FsmOutput t;
  for (const auto& c : scene.initial_contacts) {
    ActiveContact a;
    a.robot_surface = index_of(model.surfaces, c.robot_surface);
    a.scene_surface = index_of(scene.surfaces, c.scene_surface);
    const auto& s = model.surface(c.robot_surface);
    a.pose = probe.link_pose(probe.link_index(s.frame)) * s.pose;
    t.active_contacts.push_back(a);
  }
  t.posture_base_target = scene.base_pose;
  t.posture_joint_target = model.half_sitting_vector();
  const Eigen::Vector3d com0 = probe.center_of_mass();
  const auto& rs = model.surface("RightSole");
  const Eigen::Vector3d right = probe.link_pose(probe.link_index(rs.frame)) * rs.pose.translation();
  const Eigen::Vector3d goal(right.x(), right.y(), com0.z());
  Recording rec;
  const int steps = static_cast<int>(std::lround(seconds / sim.config().time_step));
  for (int k = 0; k < steps; ++k) {
    const double a = std::clamp(sim.state().time / 2.0, 0.0, 1.0);
    t.com_target = shift ? Eigen::Vector3d(com0 + a * a * (3.0 - 2.0 * a) * (goal - com0)) : com0;
    rec.states.push_back(sim.state().robot);
    rec.targets.push_back(t);
    wbc.update(sim.state().robot, t, out);
    sim.step(out.torque);
  }
  return rec;
}

void run(benchmark::State& bench, bool shift, bool self_collision) {
  const auto model = mindstep::robot::load_robot(source_dir() / "models/hrp2/robot.yaml");
  const auto scene =
      mindstep::robot::load_scene(source_dir() / "models/scenes/flat_ground.yaml", model);
  const Recording rec = record(model, scene, shift, 3.0);
  mindstep::controller::WholeBodyQpConfig config;
  config.self_collision_avoidance = self_collision;
  WholeBodyQp wbc(model, scene, config);
  WholeBodyQpOutput out = wbc.make_output();

  std::vector<double> samples;
  samples.reserve(1 << 20);
  double solve_sum = 0.0;
  double iterations_sum = 0.0;
  std::uint64_t ticks = 0, failures = 0;
  std::size_t i = 0;
  for (auto _ : bench) {
    const auto t0 = std::chrono::steady_clock::now();
    wbc.update(rec.states[i], rec.targets[i], out);
    const auto t1 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(out.torque.data());
    if (out.status != WbcStatus::kOk) ++failures;
    solve_sum += out.solve_time;
    iterations_sum += out.iterations;
    ++ticks;
    if (samples.size() < samples.capacity()) {
      samples.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
    }
    i = (i + 1) % rec.states.size();
  }
  mindstep::bench::report_samples(bench, samples);
  bench.counters["qp_solve_us"] = ticks ? 1e6 * solve_sum / static_cast<double>(ticks) : 0.0;
  bench.counters["qp_iterations"] = ticks ? iterations_sum / static_cast<double>(ticks) : 0.0;
  bench.counters["qp_variables"] = out.num_variables;
  bench.counters["failures"] = static_cast<double>(failures);
}

void BM_WholeBodyQpTickStanding(benchmark::State& bench) { run(bench, false, true); }
void BM_WholeBodyQpTickComShift(benchmark::State& bench) { run(bench, true, true); }
// Without the self-collision dampers (FCL distance queries, extra Jacobians of close pairs).
void BM_WholeBodyQpTickStandingNoSelfCollision(benchmark::State& bench) {
  run(bench, false, false);
}
BENCHMARK(BM_WholeBodyQpTickStanding)->Unit(benchmark::kMicrosecond)->MinTime(3.0);
BENCHMARK(BM_WholeBodyQpTickComShift)->Unit(benchmark::kMicrosecond)->MinTime(3.0);
BENCHMARK(BM_WholeBodyQpTickStandingNoSelfCollision)->Unit(benchmark::kMicrosecond)->MinTime(3.0);

}  // namespace

BENCHMARK_MAIN();
