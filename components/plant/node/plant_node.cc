#include "plant/node/plant_node.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "common/clock.h"
#include "plant/node/final_state_file.h"
#include "plant/node/plant_state_codec.h"
#include "runtime/periodic_loop.h"
#include "runtime/shutdown.h"
#include "runtime/topics.h"

namespace mindstep::plant {
namespace {

std::unique_ptr<PlantSimulation> make_simulation(const robot::RobotModel& model,
                                                 const robot::Scene& scene,
                                                 const PlantNodeConfig& cfg) {
  auto sim = std::make_unique<PlantSimulation>(model, scene);
  try {
    sim->set_pushes(cfg.pushes);  // the links are known only now
  } catch (const std::invalid_argument& e) {
    throw common::ConfigError(cfg.origin + "." + e.what());
  }
  for (const auto& p : cfg.pushes) {
    spdlog::info("push on {} at {} s for {} s: force [{}, {}, {}] N, impulse {:.3f} N·s", p.link,
                 p.start_s, p.duration_s, p.force_n.x(), p.force_n.y(), p.force_n.z(),
                 p.impulse().norm());
  }
  return sim;
}

}  // namespace

PlantNode::PlantNode(runtime::ComponentContext& ctx, PlantNodeConfig cfg)
    : ctx_(ctx),
      cfg_(std::move(cfg)),
      model_(robot::load_robot(cfg_.robot)),
      scene_(robot::load_scene(cfg_.scene, model_)),
      sim_(make_simulation(model_, scene_, cfg_)),
      joints_(static_cast<Eigen::Index>(model_.actuated_joints.size())),
      lockstep_(cfg_.mode == TimeMode::Lockstep),
      participant_(ctx.dds, "plant"),
      heartbeat_(participant_, "plant", ctx.health),
      state_writer_(participant_, lockstep_ ? runtime::topics::kRobotStateLockstep
                                            : runtime::topics::kRobotState),
      inbox_(joints_),
      total_steps_(
          static_cast<std::uint64_t>(std::llround(cfg_.duration_s / sim_->config().time_step))),
      tau_(Eigen::VectorXd::Zero(joints_)),
      torque_reader_(
          participant_,
          lockstep_ ? runtime::topics::kJointTorquesLockstep : runtime::topics::kJointTorques,
          {[this](const msg::JointTorques& t, const auto&) { inbox_.receive(t, cfg_.robot_id); },
           {},
           {}}) {}

int PlantNode::run() {
  spdlog::info("{} in {}: {} joints, {} mode{}", model_.name, scene_.name, joints_,
               lockstep_ ? "lockstep" : "real-time",
               cfg_.duration_s > 0 ? fmt::format(", {} s", cfg_.duration_s) : "");
  if (!wait_for_match()) return 0;
  ctx_.health.set_state(runtime::ComponentState::Running);
  open_record();
  const auto t0 = common::monotonic_ns();
  if (lockstep_) {
    run_lockstep();
  } else if (!run_realtime()) {
    return 0;
  }
  report((common::monotonic_ns() - t0) * 1e-9);
  return 0;
}

bool PlantNode::wait_for_match() {
  const auto until =
      std::chrono::steady_clock::now() + std::chrono::duration<double>(cfg_.start_timeout_s);
  while (torque_reader_.matched() == 0 || state_writer_.matched() == 0) {
    if (runtime::Shutdown::wait_for(std::chrono::milliseconds(10))) return false;
    if (std::chrono::steady_clock::now() > until) {
      throw std::runtime_error("no torque publisher matched within plant.start_timeout_s = " +
                               std::to_string(cfg_.start_timeout_s) + " s");
    }
  }
  return true;
}

void PlantNode::open_record() {
  if (!cfg_.record_file.empty())
    record_.emplace(cfg_.record_file, model_.actuated_joints, cfg_.record_every);
}

void PlantNode::run_lockstep() {
  publish();
  while (!runtime::Shutdown::requested() &&
         (total_steps_ == 0 || sim_->state().step < total_steps_)) {
    if (!wait_for_answer(sim_->state().step)) break;
    ctx_.health.add_in();
    step();
    publish();
  }
}

bool PlantNode::wait_for_answer(std::uint64_t k) {
  std::unique_lock lock(inbox_.mutex);
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                            std::chrono::duration<double>(cfg_.torque_timeout_s));
  while (!(inbox_.fresh && inbox_.answers_step == k)) {
    inbox_.fresh = false;  // an answer to an older state is stale; wait for ours
    const auto wake = std::min<std::chrono::steady_clock::time_point>(
        deadline, std::chrono::steady_clock::now() + std::chrono::milliseconds(50));
    if (inbox_.cv.wait_until(lock, wake) == std::cv_status::timeout &&
        std::chrono::steady_clock::now() > deadline) {
      throw std::runtime_error("lockstep: no torque answered state " + std::to_string(k) +
                               " within " + std::to_string(cfg_.torque_timeout_s) + " s");
    }
    if (runtime::Shutdown::requested()) break;
  }
  if (runtime::Shutdown::requested()) return false;
  inbox_.fresh = false;
  tau_ = inbox_.tau;
  return true;
}

bool PlantNode::run_realtime() {
  if (!wait_for_first_torque()) return false;
  runtime::PeriodicLoop loop(std::chrono::nanoseconds(std::llround(sim_->config().time_step * 1e9)),
                             &ctx_.health);
  loop.run([this](std::uint64_t) {
    take_torque();
    step();
    publish();
    return total_steps_ == 0 || sim_->state().step < total_steps_;
  });
  return true;
}

// The first step waits for the first torque. Matching is seen from each side on its own: the
// torque publisher's writer may match this reader some 100 ms after this side saw it, and
// whatever it writes before is lost. Stepping on meanwhile integrated zero torques; the robot
// sagged for 0.1-0.3 s, the controller's first answer to the large posture error threw it
// 0.2-0.3 m up, and it fell (1 start in 6 with mindstep-hold). The initial state is published
// again every 10 ms until an answer comes.
bool PlantNode::wait_for_first_torque() {
  const auto first_wait = std::chrono::steady_clock::now();
  const auto first_until = first_wait + std::chrono::duration<double>(cfg_.start_timeout_s);
  publish();
  for (;;) {
    std::unique_lock lock(inbox_.mutex);
    if (inbox_.cv.wait_for(lock, std::chrono::milliseconds(10), [&] { return inbox_.any; })) break;
    lock.unlock();
    if (runtime::Shutdown::requested()) return false;
    if (std::chrono::steady_clock::now() > first_until) {
      throw std::runtime_error(
          "no torque answered the initial state within plant.start_timeout_s = " +
          std::to_string(cfg_.start_timeout_s) + " s");
    }
    state_msg_.publish_time_ns(common::wall_time_ns());  // the same state again, not recorded twice
    state_writer_.write(state_msg_);
  }
  spdlog::info(
      "first torque {:.1f} ms after the initial state",
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - first_wait)
          .count());
  return true;
}

void PlantNode::take_torque() {
  std::lock_guard lock(inbox_.mutex);
  if (inbox_.fresh) {
    // The torque should answer the state published just before; an older answer is late.
    if (inbox_.answers_step + 1 < sim_->state().step) ++late_;
    tau_ = inbox_.tau;
    inbox_.fresh = false;
    ctx_.health.add_in();
  } else if (inbox_.any) {
    ++missing_;  // zero-order hold on the last torque
  }
}

void PlantNode::step() {
  const std::int64_t t0 = common::monotonic_ns();
  const auto status = sim_->step(tau_);
  const double us = static_cast<double>(common::monotonic_ns() - t0) * 1e-3;
  step_sum_us_ += us;
  step_max_us_ = std::max(step_max_us_, us);
  if (status == StepStatus::TorqueSaturated) ++saturated_;
  if (status == StepStatus::Diverged)
    throw std::runtime_error("simulation diverged at step " + std::to_string(sim_->state().step));
}

void PlantNode::publish() {
  if (record_) record_->row(sim_->state());
  to_message(sim_->state(), cfg_.robot_id, state_msg_);
  state_msg_.publish_time_ns(common::wall_time_ns());
  state_writer_.write(state_msg_);
  ctx_.health.add_out();
}

void PlantNode::report(double wall) {
  if (record_ && !record_->close()) spdlog::error("{}: write failed", cfg_.record_file.string());
  const auto snap = ctx_.health.snapshot_and_reset_periods();
  const auto& s = sim_->state();
  spdlog::info(
      "{} steps ({:.3f} s simulated) in {:.3f} s wall, real-time factor {:.2f}; "
      "torques received {}, rejected {}, missing steps {}, late {}, saturated steps {}, "
      "loop overruns {}, period jitter {:.1f} us, max {:.1f} us",
      s.step, s.time, wall, s.time / wall, inbox_.received, inbox_.rejected, missing_, late_,
      saturated_, snap.overruns, snap.period_jitter_us, snap.period_max_us);
  if (!inbox_.last_error.empty()) spdlog::warn("last rejected torque: {}", inbox_.last_error);
  if (!cfg_.final_state_file.empty()) {
    const RunStats st{.torques = inbox_.received,
                      .rejected = inbox_.rejected,
                      .missing = missing_,
                      .late = late_,
                      .saturated = saturated_,
                      .overruns = snap.overruns,
                      .jitter_us = snap.period_jitter_us,
                      .max_period_us = snap.period_max_us,
                      .wall_s = wall,
                      .step_mean_us = s.step > 0 ? step_sum_us_ / static_cast<double>(s.step) : 0.0,
                      .step_max_us = step_max_us_};
    write_final_state(s, st, cfg_.final_state_file);
  }
  state_writer_.wait_for_acknowledgments(1.0);
}

}  // namespace mindstep::plant
