// The whole controller tick (WholeBodyController::update: measurement, FSM, reference shaping,
// whole-body QP with joint-limit, self- and scene-collision dampers, torques) of the 36-DOF HRP-2
// on the stair scene, executing the Figure 5 plan (models/plans/stair.yaml), against the paper's
// 2.661 ms per tick at 200 Hz (goal: <= 0.25 ms, so that it runs at 1 kHz). Issue #4 §7.
//
// Tick cost at a fixed input: the in-process lockstep climb (one controller tick per 1-kHz plant
// step) is run to a known time, then update() is timed on that tick's measurement, repeated. The
// state and time do not move, so the FSM stays in its phase; the shaped references and the QP's
// warm start settle, so the QP's iterations can be fewer than in operation (the climb benchmark
// below gives the in-operation distribution). Two snapshots: t = 0.5 s, double support (ShiftCom
// towards the right sole), and t = 1.5 s, single support with the left foot moving to its
// way-point over the step edge (the scene-collision dampers active). The climb's label lists the
// FSM's transition times, to re-check these when the controller changes.
//
// Climb: the whole lockstep climb (plant step + controller tick) until the FSM is done, as
// simulated seconds per wall second, with the controller tick's distribution per support phase.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "bench_support/sample_counters.h"
#include "controller/whole_body_controller.h"
#include "dynamics/simbody_robot.h"
#include "plan/contact_plan.h"
#include "plant/plant_simulation.h"
#include "robot/robot_model.h"
#include "robot/scene.h"

namespace {

using mindstep::controller::ControllerStatus;
using mindstep::controller::FsmPhase;
using mindstep::controller::WholeBodyController;
using mindstep::controller::WholeBodyControllerInput;
using mindstep::controller::WholeBodyControllerOutput;
using Clock = std::chrono::steady_clock;

std::filesystem::path source_dir() {
  if (const char* env = std::getenv("MINDSTEP_SOURCE_DIR"); env != nullptr && *env != '\0') {
    return env;
  }
  return MINDSTEP_CONTROLLER_BENCH_SOURCE_DIR;
}

double micros(Clock::duration d) { return std::chrono::duration<double, std::micro>(d).count(); }

// The in-process lockstep loop of the controller tests (tests/controller/closed_loop.cc).
struct Loop {
  Loop()
      : robot(mindstep::robot::load_robot(source_dir() / "models/hrp2/robot.yaml")),
        scene(mindstep::robot::load_scene(source_dir() / "models/scenes/stair.yaml", robot)),
        sim(robot, scene),
        controller(mindstep::plans::load_contact_plan(source_dir() / "models/plans/stair.yaml"),
                   robot, scene),
        in(robot),
        out(controller.make_output()) {}

  // Fills `in` from the plant's current state (what the robot-state topic carries).
  void measure() {
    const mindstep::plant::PlantState& s = sim.state();
    in.time = s.time;
    in.state = s.robot;
    for (std::size_t i = 0; i < s.contacts.size(); ++i) in.surface_force[i] = s.contacts[i].force;
    in.has_command = false;
    in.command = 0;
  }
  void step() {
    measure();
    controller.update(in, out);
    sim.step(out.qp.torque);
  }
  bool fallen() const { return sim.robot().center_of_mass().z() < 0.5; }

  mindstep::robot::RobotModel robot;
  mindstep::robot::Scene scene;
  mindstep::plant::PlantSimulation sim;
  WholeBodyController controller;
  WholeBodyControllerInput in;
  WholeBodyControllerOutput out;
};

std::string phase_label(const WholeBodyControllerOutput& out, const Loop& loop) {
  std::string label = mindstep::controller::fsm_phase_name(out.fsm.phase);
  if (out.fsm.moving_surface >= 0) {
    label +=
        ", moving " + loop.robot.surfaces[static_cast<std::size_t>(out.fsm.moving_surface)].name;
  } else {
    label += ", no moving surface";
  }
  return label + ", " + std::to_string(out.qp.num_contacts) + " contacts";
}

void tick_at(benchmark::State& bench, double time) {
  auto loop = std::make_unique<Loop>();
  while (loop->sim.state().time < time - 1e-9) {
    loop->step();
    if (loop->fallen()) {
      bench.SkipWithError("the robot fell before the snapshot time");
      return;
    }
  }
  loop->measure();
  const WholeBodyControllerInput in = loop->in;  // the fixed input
  WholeBodyControllerOutput& out = loop->out;

  std::vector<double> samples;
  samples.reserve(1 << 20);
  double solve_sum = 0.0, qp_tick_sum = 0.0, iterations_sum = 0.0;
  std::uint64_t ticks = 0, failures = 0;
  for (auto _ : bench) {
    const auto t0 = Clock::now();
    loop->controller.update(in, out);
    const auto t1 = Clock::now();
    benchmark::DoNotOptimize(out.qp.torque.data());
    if (out.status != ControllerStatus::kOk) ++failures;
    solve_sum += out.qp.solve_time;
    qp_tick_sum += out.qp.tick_time;
    iterations_sum += out.qp.iterations;
    ++ticks;
    if (samples.size() < samples.capacity()) samples.push_back(micros(t1 - t0));
  }
  const double mean = mindstep::bench::report_samples(bench, samples);
  const double n = ticks ? static_cast<double>(ticks) : 1.0;
  // The split: the QP's model update + assembly (dynamics queries, tasks, dampers) and solve;
  // the rest of the tick is measurement forward kinematics, FSM and shaping.
  bench.counters["qp_solve_us"] = 1e6 * solve_sum / n;
  bench.counters["qp_model_assembly_us"] = 1e6 * (qp_tick_sum - solve_sum) / n;
  bench.counters["fsm_shaping_measure_us"] = mean - 1e6 * qp_tick_sum / n;
  bench.counters["qp_iterations"] = iterations_sum / n;
  bench.counters["qp_variables"] = out.qp.num_variables;
  bench.counters["qp_equalities"] = out.qp.num_equalities;
  bench.counters["qp_inequalities"] = out.qp.num_inequalities;
  bench.counters["min_scene_distance_m"] = out.qp.min_scene_distance;
  bench.counters["failures"] = static_cast<double>(failures);
  bench.SetLabel("t = " + std::to_string(time).substr(0, 4) + " s: " + phase_label(out, *loop));
}

void BM_ControllerTickDoubleSupport(benchmark::State& bench) { tick_at(bench, 0.5); }
void BM_ControllerTickSingleSupportMovingFoot(benchmark::State& bench) { tick_at(bench, 1.5); }

void BM_StairClimbLockstep(benchmark::State& bench) {
  double sim_seconds = 0.0, wall_seconds = 0.0, plant_us = 0.0, done_time = -1.0;
  std::vector<double> all, both_feet, one_foot;
  double iterations_sum = 0.0;
  std::uint64_t ticks = 0, failures = 0, max_iterations = 0;
  std::string transitions;  // of the last climb: where the snapshot times come from
  for (auto _ : bench) {
    bench.PauseTiming();
    auto loop = std::make_unique<Loop>();  // model loading is not part of the climb
    const double max_time = 40.0;
    bench.ResumeTiming();
    const auto start = Clock::now();
    done_time = -1.0;
    transitions.clear();
    int last_phase = -1, last_moving = -2;
    while (loop->sim.state().time < max_time) {
      loop->measure();
      loop->controller.update(loop->in, loop->out);
      const auto t1 = Clock::now();
      loop->sim.step(loop->out.qp.torque);
      plant_us += micros(Clock::now() - t1);
      const WholeBodyControllerOutput& out = loop->out;
      if (static_cast<int>(out.fsm.phase) != last_phase || out.fsm.moving_surface != last_moving) {
        last_phase = static_cast<int>(out.fsm.phase);
        last_moving = out.fsm.moving_surface;
        char at[32];
        std::snprintf(at, sizeof at, "@%.2f ", loop->in.time);
        transitions += std::string(mindstep::controller::fsm_phase_name(out.fsm.phase)) +
                       (last_moving >= 0 ? "(moving)" : "") + at;
      }
      const double tick_us = 1e6 * out.tick_time;
      all.push_back(tick_us);
      (out.fsm.moving_surface >= 0 ? one_foot : both_feet).push_back(tick_us);
      iterations_sum += out.qp.iterations;
      max_iterations =
          std::max<std::uint64_t>(max_iterations, static_cast<std::uint64_t>(out.qp.iterations));
      if (out.status != ControllerStatus::kOk) ++failures;
      ++ticks;
      if (out.fsm.phase == FsmPhase::Done) {
        done_time = loop->sim.state().time;
        break;
      }
      if (loop->fallen()) break;
    }
    wall_seconds += std::chrono::duration<double>(Clock::now() - start).count();
    sim_seconds += loop->sim.state().time;
  }
  bench.SetLabel(transitions);
  if (done_time < 0.0) bench.SkipWithError("the climb did not finish (fall or timeout)");
  const double n = ticks ? static_cast<double>(ticks) : 1.0;
  bench.counters["real_time_factor"] = wall_seconds > 0.0 ? sim_seconds / wall_seconds : 0.0;
  bench.counters["sim_s_per_climb"] = sim_seconds / static_cast<double>(bench.iterations());
  bench.counters["plant_step_us"] = plant_us / n;
  bench.counters["qp_iterations"] = iterations_sum / n;
  bench.counters["qp_iterations_max"] = static_cast<double>(max_iterations);
  bench.counters["failures"] = static_cast<double>(failures);
  mindstep::bench::report_samples(bench, all);  // mean_us, p99_us, max_us: every tick
  for (auto& [name, samples] : {std::pair{"double", &both_feet}, std::pair{"single", &one_foot}}) {
    std::sort(samples->begin(), samples->end());
    if (samples->empty()) continue;
    double sum = 0.0;
    for (double s : *samples) sum += s;
    const std::string prefix = std::string(name) + "_support_";
    bench.counters[prefix + "mean_us"] = sum / static_cast<double>(samples->size());
    bench.counters[prefix + "p99_us"] = (*samples)[samples->size() * 99 / 100];
    bench.counters[prefix + "max_us"] = samples->back();
  }
}

// What one collision-damper row costs: nᵀJ at a witness point on the right hand, from the full
// 6 x nv frame Jacobian, or from SimbodyRobot::frame_jacobian_row (the dampers' path).
struct HandQuery {
  HandQuery()
      : robot(mindstep::robot::load_robot(source_dir() / "models/hrp2/robot.yaml")), model(robot) {
    mindstep::dynamics::FloatingBaseState s = mindstep::dynamics::FloatingBaseState::zero(
        static_cast<Eigen::Index>(robot.actuated_joints.size()));
    s.joint_positions = robot.half_sitting_vector();
    s.joint_velocities.setConstant(0.1);
    model.set_state(s);
    link = model.link_index("RARM_LINK6");
  }
  mindstep::robot::RobotModel robot;
  mindstep::dynamics::SimbodyRobot model;
  int link = 0;
  const Eigen::Vector3d point{0.02, -0.01, -0.05};
  const Eigen::Vector3d n = Eigen::Vector3d(0.3, -0.5, 0.8).normalized();
};

void BM_DamperRowFromFullJacobian(benchmark::State& bench) {
  HandQuery q;
  Eigen::MatrixXd J(6, q.model.num_velocities());
  Eigen::RowVectorXd row(q.model.num_velocities());
  for (auto _ : bench) {
    q.model.frame_jacobian(q.link, q.point, J);
    row.noalias() = q.n.transpose() * J.topRows<3>();
    benchmark::DoNotOptimize(row.data());
  }
}
void BM_DamperRowFromFrameJacobianRow(benchmark::State& bench) {
  HandQuery q;
  Eigen::RowVectorXd row(q.model.num_velocities());
  for (auto _ : bench) {
    q.model.frame_jacobian_row(q.link, q.point, q.n, row);
    benchmark::DoNotOptimize(row.data());
  }
}
BENCHMARK(BM_DamperRowFromFullJacobian)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_DamperRowFromFrameJacobianRow)->Unit(benchmark::kMicrosecond);

BENCHMARK(BM_ControllerTickDoubleSupport)->Unit(benchmark::kMicrosecond)->MinTime(2.0);
BENCHMARK(BM_ControllerTickSingleSupportMovingFoot)->Unit(benchmark::kMicrosecond)->MinTime(2.0);
// One whole climb per iteration (~19 s simulated).
BENCHMARK(BM_StairClimbLockstep)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
