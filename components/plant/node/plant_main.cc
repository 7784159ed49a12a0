// mindstep-plant: the Simbody plant at 1 kHz, a drop-in for the robot's driver: it subscribes
// joint torques and publishes the robot state on the same topics a real robot would.
// Real-time mode: wall-clock paced, zero-order hold on the last torque, late and missing torque
// samples counted. Lockstep mode: state k is published, the step waits for the torque answering
// it, then advances; as fast as the machine allows and bit-reproducible.

#include <spdlog/spdlog.h>

#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <memory>
#include <mutex>

#include "common/clock.h"
#include "dynamics/codec/robot_state_codec.h"
#include "mindstep/msg/JointTorquesPubSubTypes.h"
#include "mindstep/msg/RobotStatePubSubTypes.h"
#include "plant/node/plant_node_config.h"
#include "plant/node/plant_state_codec.h"
#include "plant/plant_simulation.h"
#include "robot/robot_model.h"
#include "robot/scene.h"
#include "runtime/component_main.h"
#include "runtime/heartbeat.h"
#include "runtime/periodic_loop.h"
#include "runtime/reader.h"
#include "runtime/shutdown.h"
#include "runtime/writer.h"

using namespace mindstep;

namespace {

struct RunStats {
  std::uint64_t torques = 0, rejected = 0, missing = 0, late = 0, saturated = 0, overruns = 0;
  double jitter_us = 0, max_period_us = 0, wall_s = 0;
};

void write_final_state(const plant::PlantState& s, const RunStats& st,
                       const std::filesystem::path& file) {
  FILE* f = std::fopen(file.c_str(), "w");
  if (f == nullptr) throw std::runtime_error(file.string() + ": cannot write the final state");
  // %.17g: every double round-trips, so two files are equal iff the states are bit-identical.
  std::fprintf(f, "step %llu\ntime %.17g\n", static_cast<unsigned long long>(s.step), s.time);
  const auto& r = s.robot;
  std::fprintf(f, "base_position %.17g %.17g %.17g\n", r.base_position.x(), r.base_position.y(),
               r.base_position.z());
  std::fprintf(f, "base_orientation %.17g %.17g %.17g %.17g\n", r.base_orientation.w(),
               r.base_orientation.x(), r.base_orientation.y(), r.base_orientation.z());
  std::fprintf(f, "joint_position");
  for (Eigen::Index j = 0; j < r.joint_positions.size(); ++j)
    std::fprintf(f, " %.17g", r.joint_positions[j]);
  std::fprintf(f, "\njoint_velocity");
  for (Eigen::Index j = 0; j < r.joint_velocities.size(); ++j)
    std::fprintf(f, " %.17g", r.joint_velocities[j]);
  std::fprintf(f, "\n");
  // Run figures after the state (they differ between runs; the state lines above must not).
  std::fprintf(
      f,
      "stats torques %llu rejected %llu missing %llu late %llu saturated %llu overruns %llu "
      "jitter_us %.3f max_period_us %.3f wall_s %.6f\n",
      (unsigned long long)st.torques, (unsigned long long)st.rejected,
      (unsigned long long)st.missing, (unsigned long long)st.late, (unsigned long long)st.saturated,
      (unsigned long long)st.overruns, st.jitter_us, st.max_period_us, st.wall_s);
  std::fclose(f);
}

struct TorqueInbox {
  std::mutex mutex;
  std::condition_variable cv;
  Eigen::VectorXd tau;
  std::uint64_t answers_step = 0;
  bool fresh = false;
  bool any = false;
  std::uint64_t received = 0, rejected = 0;
  std::string last_error;
};

int run(runtime::ComponentContext& ctx) {
  const auto cfg = plant::read_plant_node_config(ctx.config, "plant");
  ctx.config.finish();
  const auto model = robot::load_robot(cfg.robot);
  const auto scene = robot::load_scene(cfg.scene, model);
  plant::PlantSimulation sim(model, scene);
  try {
    sim.set_pushes(cfg.pushes);  // the links are known only now
  } catch (const std::invalid_argument& e) {
    throw common::ConfigError(cfg.origin + "." + e.what());
  }
  for (const auto& p : cfg.pushes) {
    spdlog::info("push on {} at {} s for {} s: force [{}, {}, {}] N, impulse {:.3f} N·s", p.link,
                 p.start_s, p.duration_s, p.force_n.x(), p.force_n.y(), p.force_n.z(),
                 p.impulse().norm());
  }
  const auto n = static_cast<Eigen::Index>(model.actuated_joints.size());
  const bool lockstep = cfg.mode == plant::TimeMode::Lockstep;

  runtime::Participant participant(ctx.dds, "plant");
  runtime::HeartbeatPublisher heartbeat(participant, "plant", ctx.health);
  runtime::Writer<msg::RobotStatePubSubType> state_writer(
      participant, lockstep ? runtime::topics::kRobotStateLockstep : runtime::topics::kRobotState);
  TorqueInbox inbox;
  inbox.tau = Eigen::VectorXd::Zero(n);
  Eigen::VectorXd scratch = Eigen::VectorXd::Zero(n);
  runtime::Reader<msg::JointTorquesPubSubType> torque_reader(
      participant,
      lockstep ? runtime::topics::kJointTorquesLockstep : runtime::topics::kJointTorques,
      {[&](const msg::JointTorques& t, const auto&) {
         std::string err;
         std::lock_guard lock(inbox.mutex);
         ++inbox.received;
         if (t.robot_id().to_string() != cfg.robot_id) return;
         if (!dynamics::torques_from_message(t, scratch, err)) {
           ++inbox.rejected;
           inbox.last_error = err;
           return;
         }
         inbox.tau = scratch;
         inbox.answers_step = t.answers_step();
         inbox.fresh = true;
         inbox.any = true;
         inbox.cv.notify_all();
       },
       {},
       {}});

  spdlog::info("{} in {}: {} joints, {} mode{}", model.name, scene.name, n,
               lockstep ? "lockstep" : "real-time",
               cfg.duration_s > 0 ? fmt::format(", {} s", cfg.duration_s) : "");
  const auto until =
      std::chrono::steady_clock::now() + std::chrono::duration<double>(cfg.start_timeout_s);
  while (torque_reader.matched() == 0 || state_writer.matched() == 0) {
    if (runtime::Shutdown::wait_for(std::chrono::milliseconds(10))) return 0;
    if (std::chrono::steady_clock::now() > until) {
      throw std::runtime_error("no torque publisher matched within plant.start_timeout_s = " +
                               std::to_string(cfg.start_timeout_s) + " s");
    }
  }
  const auto total_steps =
      static_cast<std::uint64_t>(std::llround(cfg.duration_s / sim.config().time_step));
  msg::RobotState state_msg;
  Eigen::VectorXd tau = Eigen::VectorXd::Zero(n);
  std::uint64_t missing = 0, late = 0, saturated = 0;
  ctx.health.set_state(runtime::ComponentState::Running);
  // Recording is buffered by stdio and flushed at the end; a row is ~600 bytes, so 100 Hz over
  // the paper's 5-min phase stays under 20 MB.
  // Owned so that a run ended by an exception (e.g. divergence) still flushes what it recorded.
  std::unique_ptr<FILE, int (*)(FILE*)> record_owner(nullptr, &std::fclose);
  FILE* record = nullptr;
  if (!cfg.record_file.empty()) {
    record = std::fopen(cfg.record_file.c_str(), "w");
    record_owner.reset(record);
    if (record == nullptr)
      throw std::runtime_error(cfg.record_file.string() +
                               ": cannot open the run record for writing");
    std::fprintf(record, "t,x,y,z,qw,qx,qy,qz");
    for (const auto& j : model.actuated_joints) std::fprintf(record, ",%s", j.c_str());
    std::fprintf(record, "\n");
  }
  auto record_row = [&] {
    if (record == nullptr || sim.state().step % static_cast<std::uint64_t>(cfg.record_every) != 0)
      return;
    const auto& r = sim.state().robot;
    std::fprintf(record, "%.6f,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g", sim.state().time,
                 r.base_position.x(), r.base_position.y(), r.base_position.z(),
                 r.base_orientation.w(), r.base_orientation.x(), r.base_orientation.y(),
                 r.base_orientation.z());
    for (Eigen::Index j = 0; j < r.joint_positions.size(); ++j)
      std::fprintf(record, ",%.9g", r.joint_positions[j]);
    std::fprintf(record, "\n");
  };
  auto publish = [&] {
    record_row();
    plant::to_message(sim.state(), cfg.robot_id, state_msg);
    state_msg.publish_time_ns(common::wall_time_ns());
    state_writer.write(state_msg);
    ctx.health.add_out();
  };
  auto step = [&] {
    const auto status = sim.step(tau);
    if (status == plant::StepStatus::TorqueSaturated) ++saturated;
    if (status == plant::StepStatus::Diverged)
      throw std::runtime_error("simulation diverged at step " + std::to_string(sim.state().step));
  };
  const auto t0 = common::monotonic_ns();
  if (lockstep) {
    publish();
    while (!runtime::Shutdown::requested() &&
           (total_steps == 0 || sim.state().step < total_steps)) {
      const std::uint64_t k = sim.state().step;
      {
        std::unique_lock lock(inbox.mutex);
        const auto deadline = std::chrono::steady_clock::now() +
                              std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                  std::chrono::duration<double>(cfg.torque_timeout_s));
        while (!(inbox.fresh && inbox.answers_step == k)) {
          inbox.fresh = false;  // an answer to an older state is stale; wait for ours
          const auto wake = std::min<std::chrono::steady_clock::time_point>(
              deadline, std::chrono::steady_clock::now() + std::chrono::milliseconds(50));
          if (inbox.cv.wait_until(lock, wake) == std::cv_status::timeout &&
              std::chrono::steady_clock::now() > deadline) {
            throw std::runtime_error("lockstep: no torque answered state " + std::to_string(k) +
                                     " within " + std::to_string(cfg.torque_timeout_s) + " s");
          }
          if (runtime::Shutdown::requested()) break;
        }
        if (runtime::Shutdown::requested()) break;
        inbox.fresh = false;
        tau = inbox.tau;
      }
      ctx.health.add_in();
      step();
      publish();
    }
  } else {
    // The first step waits for the first torque. Matching is seen from each side on its own: the
    // torque publisher's writer may match this reader some 100 ms after this side saw it, and
    // whatever it writes before is lost. Stepping on meanwhile integrated zero torques; the
    // robot sagged for 0.1-0.3 s, the controller's first answer to the large posture error threw
    // it 0.2-0.3 m up, and it fell (1 start in 6 with mindstep-hold). The initial state is
    // published again every 10 ms until an answer comes.
    {
      const auto first_wait = std::chrono::steady_clock::now();
      const auto first_until = first_wait + std::chrono::duration<double>(cfg.start_timeout_s);
      publish();
      for (;;) {
        std::unique_lock lock(inbox.mutex);
        if (inbox.cv.wait_for(lock, std::chrono::milliseconds(10), [&] { return inbox.any; }))
          break;
        lock.unlock();
        if (runtime::Shutdown::requested()) return 0;
        if (std::chrono::steady_clock::now() > first_until) {
          throw std::runtime_error(
              "no torque answered the initial state within plant.start_timeout_s = " +
              std::to_string(cfg.start_timeout_s) + " s");
        }
        state_msg.publish_time_ns(
            common::wall_time_ns());  // the same state again, not recorded twice
        state_writer.write(state_msg);
      }
      spdlog::info(
          "first torque {:.1f} ms after the initial state",
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - first_wait)
              .count());
    }
    runtime::PeriodicLoop loop(std::chrono::nanoseconds(std::llround(sim.config().time_step * 1e9)),
                               &ctx.health);
    loop.run([&](std::uint64_t) {
      {
        std::lock_guard lock(inbox.mutex);
        if (inbox.fresh) {
          // The torque should answer the state published just before; an older answer is late.
          if (inbox.answers_step + 1 < sim.state().step) ++late;
          tau = inbox.tau;
          inbox.fresh = false;
          ctx.health.add_in();
        } else if (inbox.any) {
          ++missing;  // zero-order hold on the last torque
        }
      }
      step();
      publish();
      return total_steps == 0 || sim.state().step < total_steps;
    });
  }
  const double wall = (common::monotonic_ns() - t0) * 1e-9;
  if (record != nullptr && std::fclose(record_owner.release()) != 0) {
    spdlog::error("{}: write failed", cfg.record_file.string());
  }
  const auto snap = ctx.health.snapshot_and_reset_periods();
  spdlog::info(
      "{} steps ({:.3f} s simulated) in {:.3f} s wall, real-time factor {:.2f}; torques received "
      "{}, "
      "rejected {}, missing steps {}, late {}, saturated steps {}, loop overruns {}, period jitter "
      "{:.1f} us, max {:.1f} us",
      sim.state().step, sim.state().time, wall, sim.state().time / wall, inbox.received,
      inbox.rejected, missing, late, saturated, snap.overruns, snap.period_jitter_us,
      snap.period_max_us);
  if (!inbox.last_error.empty()) spdlog::warn("last rejected torque: {}", inbox.last_error);
  if (!cfg.final_state_file.empty()) {
    const RunStats st{
        inbox.received,        inbox.rejected,     missing, late, saturated, snap.overruns,
        snap.period_jitter_us, snap.period_max_us, wall};
    write_final_state(sim.state(), st, cfg.final_state_file);
  }
  state_writer.wait_for_acknowledgments(1.0);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  runtime::ComponentMain main{"plant", "Simbody plant of the humanoid at 1 kHz", {}, run};
  main.config_keys = [] { return plant::plant_node_config_keys("plant"); };
  main.effective_config = [](common::ConfigNode& root) {
    return plant::dump_plant_node_config(plant::read_plant_node_config(root, "plant"), "plant");
  };
  return runtime::run_component(main, argc, argv);
}
