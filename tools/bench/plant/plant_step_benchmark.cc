// One 1-ms plant step of the 36-DOF HRP-2 model standing on both feet on flat ground (paper:
// 0.389 ms per step; goal <= 0.1 ms). Reports the mean (Google Benchmark's time), the p99 of
// individually timed steps and the plant's real-time factor (simulated time / wall time).
// The torques are a joint PD about half-sitting plus a constant gravity feed-forward computed once
// from the model's queries, so the robot stands still for the whole run; their cost (a few
// vector operations) is inside the timing.

#include <benchmark/benchmark.h>

#include <Eigen/Cholesky>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <numeric>
#include <vector>

#include "bench_support/sample_counters.h"
#include "plant/plant_simulation.h"
#include "robot/robot_model.h"
#include "robot/scene.h"

namespace {

using mindstep::plant::PlantSimulation;

std::filesystem::path source_dir() {
  if (const char* env = std::getenv("MINDSTEP_SOURCE_DIR"); env != nullptr && *env != '\0') {
    return env;
  }
  return MINDSTEP_PLANT_BENCH_SOURCE_DIR;
}

void BM_PlantStepStandingHrp2(benchmark::State& bench) {
  const auto model = mindstep::robot::load_robot(source_dir() / "models/hrp2/robot.yaml");
  const auto scene =
      mindstep::robot::load_scene(source_dir() / "models/scenes/flat_ground.yaml", model);
  PlantSimulation sim(model, scene);
  const auto& robot = sim.robot();
  const int n = robot.num_joints();
  const int nv = robot.num_velocities();

  // Static feed-forward: gravity balanced by least-norm sole wrenches.
  Eigen::VectorXd g(nv);
  robot.gravity_forces(g);
  Eigen::MatrixXd Jc(12, nv), J(6, nv);
  int row = 0;
  for (const char* name : {"LeftSole", "RightSole"}) {
    const auto& s = model.surface(name);
    robot.frame_jacobian(robot.link_index(s.frame), s.pose.translation(), J);
    Jc.middleRows(row, 6) = J;
    row += 6;
  }
  const Eigen::MatrixXd A = Jc.leftCols(6).transpose();
  const Eigen::VectorXd w = A.transpose() * (A * A.transpose()).ldlt().solve(g.head<6>());
  const Eigen::VectorXd ff = g.tail(n) - Jc.rightCols(n).transpose() * w;
  Eigen::MatrixXd M(nv, nv);
  robot.mass_matrix(M);
  const Eigen::MatrixXd Minv = M.inverse();
  Eigen::VectorXd kp(n), kd(n);
  for (int j = 0; j < n; ++j) {
    const double inertia = 1.0 / Minv(6 + j, 6 + j);
    kp[j] = std::min(2000.0, 0.09 * inertia / 1e-6);
    kd[j] = std::min(2.0 * std::sqrt(kp[j] * inertia), 0.3 * inertia / 1e-3);
  }
  const Eigen::VectorXd posture = model.half_sitting_vector();
  Eigen::VectorXd tau(n);

  std::vector<double> samples;
  samples.reserve(1 << 20);
  std::uint64_t bad = 0;
  for (auto _ : bench) {
    const auto t0 = std::chrono::steady_clock::now();
    const auto& s = sim.state().robot;
    tau = ff + kp.cwiseProduct(posture - s.joint_positions) - kd.cwiseProduct(s.joint_velocities);
    const auto status = sim.step(tau);
    const auto t1 = std::chrono::steady_clock::now();
    if (status == mindstep::plant::StepStatus::Diverged) ++bad;
    if (samples.size() < samples.capacity()) {
      samples.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
    }
  }
  const double mean = mindstep::bench::report_samples(bench, samples);
  bench.counters["real_time_factor"] = mean > 0.0 ? 1000.0 / mean : 0.0;
  bench.counters["base_z_m"] = sim.state().robot.base_position.z();
  bench.counters["diverged_steps"] = static_cast<double>(bad);
}
BENCHMARK(BM_PlantStepStandingHrp2)->Unit(benchmark::kMicrosecond)->MinTime(3.0);

}  // namespace

BENCHMARK_MAIN();
