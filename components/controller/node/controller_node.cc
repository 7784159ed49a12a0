#include "controller/node/controller_node.h"

#include <spdlog/spdlog.h>

#include <limits>
#include <stdexcept>
#include <string>

#include "common/clock.h"
#include "common/config.h"
#include "dynamics/codec/robot_state_codec.h"
#include "plan/codec/contact_plan_codec.h"
#include "runtime/shutdown.h"

namespace mindstep::controller {

namespace {

template <class PubSubT, class F>
typename runtime::Reader<PubSubT>::Callbacks on_sample(F f) {
  return {[f](const typename PubSubT::type& s, const auto&) { f(s); }, {}, {}};
}

}  // namespace

ControllerNode::ControllerNode(runtime::ComponentContext& ctx, ControllerNodeConfig cfg)
    : ctx_(ctx),
      cfg_(std::move(cfg)),
      model_(robot::load_robot(cfg_.robot)),
      scene_(robot::load_scene(cfg_.scene, model_)),
      n_(model_.actuated_joints.size()),
      lockstep_(cfg_.mode == NodeTimeMode::Lockstep),
      participant_(ctx.dds, "controller"),
      heartbeat_(participant_, "controller", ctx.health),
      torque_writer_(participant_, lockstep_ ? runtime::topics::kJointTorquesLockstep
                                             : runtime::topics::kJointTorques),
      status_writer_(participant_, lockstep_ ? runtime::topics::kControllerStatusLockstep
                                             : runtime::topics::kControllerStatus),
      state_reader_(
          participant_,
          lockstep_ ? runtime::topics::kRobotStateLockstep : runtime::topics::kRobotState,
          on_sample<msg::RobotStatePubSubType>([this](const msg::RobotState& s) { on_state(s); })),
      operator_reader_(
          participant_, runtime::topics::kOperatorCommand,
          on_sample<msg::OperatorCommandPubSubType>([this](const msg::OperatorCommand& c) {
            const std::string target = c.target().to_string();
            if (target != "*" && target != ctx_.name && target != cfg_.controller_id) return;
            std::lock_guard lock(inbox_.mutex);
            inbox_.operator_actions.push_back(c.action());
          })),
      in_(model_) {
  if (cfg_.use_decoder) {
    // On the EEG clock every command counts (the run repeats bit for bit): the 64-s history
    // variant.
    decoder_reader_.emplace(participant_,
                            cfg_.command_clock == CommandClock::Eeg
                                ? runtime::topics::kDecoderOutputStream
                                : runtime::topics::kDecoderOutput,
                            on_sample<msg::DecoderOutputPubSubType>(
                                [this](const msg::DecoderOutput& d) { on_decoder_output(d); }));
  }
  if (cfg_.plan_file.empty()) request_plan();
  start_deadline_ =
      std::chrono::steady_clock::now() + std::chrono::duration<double>(cfg_.start_timeout_s);
}

void ControllerNode::on_state(const msg::RobotState& s) {
  if (s.robot_id().to_string() != cfg_.robot_id) return;
  std::lock_guard lock(inbox_.mutex);
  ++inbox_.states_received;
  if (lockstep_) {
    inbox_.in_order.push_back(s);
  } else {
    // Real time: only the newest state is worth answering; the plant holds the last torque.
    if (inbox_.latest) ++inbox_.states_dropped;
    inbox_.latest = s;
  }
  inbox_.cv.notify_all();
}

void ControllerNode::on_decoder_output(const msg::DecoderOutput& d) {
  std::lock_guard lock(inbox_.mutex);
  ++inbox_.decoder_outputs;
  inbox_.decoder_horizon_ns = std::max(inbox_.decoder_horizon_ns, d.source_time_ns());
  inbox_.decoder_p_plus = d.p_plus();
  inbox_.decoder_status = static_cast<int>(d.status());
  if (d.command() != 0) {
    inbox_.commands.push_back(
        {d.command(), d.source_time_ns(), d.input_publish_time_ns(), d.p_plus()});
  }
  if (cfg_.command_clock == CommandClock::Eeg) inbox_.cv.notify_all();
}

// Without a plan file the controller asks the planner: a PlanRequest (keyed by the controller id)
// from the scene's initial contacts to the scene's goal, answered by the ContactPlan of the same
// id (transient-local both ways, so start order does not matter).
void ControllerNode::request_plan() {
  plan_reader_.emplace(participant_, runtime::topics::kContactPlan,
                       on_sample<msg::ContactPlanPubSubType>([this](const msg::ContactPlan& p) {
                         if (p.plan_id().to_string() != cfg_.controller_id) return;
                         std::lock_guard lock(inbox_.mutex);
                         if (!inbox_.plan) inbox_.plan = p;  // the first answer is executed
                         inbox_.cv.notify_all();
                       }));
  request_writer_.emplace(participant_, runtime::topics::kPlanRequest);
  msg::PlanRequest request;
  request.request_id(cfg_.controller_id);
  request.scene(scene_.name);
  request.use_scene_initial_state(true);
  request.publish_time_ns(common::wall_time_ns());
  request_writer_->write(request);
}

bool ControllerNode::acquire_plan() {
  if (!cfg_.plan_file.empty()) {
    try {
      plan_ = plans::load_contact_plan(cfg_.plan_file);
      plans::validate_contact_plan(plan_, model_, scene_, cfg_.plan_file.filename().string());
    } catch (const std::exception& e) {
      // A bad plan file is a configuration error (exit code 2), like a bad key.
      throw common::ConfigError(std::string("controller.plan_file: ") + e.what());
    }
    return true;
  }
  spdlog::info("waiting for a contact plan on '{}'", runtime::topics::kContactPlan.name);
  std::unique_lock lock(inbox_.mutex);
  while (!inbox_.plan) {
    if (runtime::Shutdown::requested()) return false;
    if (std::chrono::steady_clock::now() > start_deadline_) {
      throw std::runtime_error("no contact plan received within controller.start_timeout_s = " +
                               std::to_string(cfg_.start_timeout_s) + " s");
    }
    inbox_.cv.wait_for(lock, std::chrono::milliseconds(50));
  }
  plan_ = plans::plan_from_message(*inbox_.plan);
  if (plan_.states.empty()) {
    throw std::runtime_error("the planner returned no plan for '" + scene_.name +
                             "': " + plan_.report);
  }
  plans::validate_contact_plan(plan_, model_, scene_, "planned '" + plan_.plan_id + "'");
  spdlog::info("plan received from the planner: {} states{}", plan_.states.size(),
               plan_.complete ? "" : " (partial)");
  summary_.plan_report = plan_.report;
  return true;
}

void ControllerNode::start_execution() {
  if (!plan_.complete) {
    spdlog::warn("plan '{}' is partial (the planner did not reach the goal): {}", plan_.plan_id,
                 plan_.report);
  }
  wbc_ = std::make_unique<WholeBodyController>(plan_, model_, scene_, cfg_.core);
  out_ = wbc_->make_output();
  spdlog::info("executing plan '{}' ({} states) on {} in {}, {} mode, decoder commands {}",
               plan_.plan_id, plan_.states.size(), model_.name, scene_.name,
               lockstep_ ? "lockstep" : "real-time", cfg_.use_decoder ? "on" : "off");
  torque_msg_.robot_id(cfg_.robot_id);
  torque_msg_.torque().resize(n_);
  status_msg_.controller_id(cfg_.controller_id);
}

int ControllerNode::run() {
  if (!acquire_plan()) return 0;
  start_execution();
  ctx_.health.set_state(runtime::ComponentState::Running);
  const int exit_code = lockstep_ ? run_lockstep() : run_realtime();
  finish();
  return exit_code;
}

// Real time: the newest state is answered; the ones that arrived while a tick ran were dropped
// on arrival (on_state), so a slow tick never makes the controller answer stale states.
int ControllerNode::run_realtime() {
  while (!runtime::Shutdown::requested()) {
    msg::RobotState state;
    DecoderCommand command;
    {
      std::unique_lock lock(inbox_.mutex);
      const Wait w = wait_for_state(lock, [this] { return inbox_.latest.has_value(); });
      if (w == Wait::Lost) return state_lost();
      if (w == Wait::Stopped) break;
      state = std::move(*inbox_.latest);
      inbox_.latest.reset();
      command = take_inputs_locked(state.source_time_ns());
    }
    if (const std::optional<int> rc = step(state, command)) return *rc;
  }
  return 0;
}

// Lockstep: every state, in order; the plant waits for each answer, which makes the run
// bit-reproducible.
int ControllerNode::run_lockstep() {
  while (!runtime::Shutdown::requested()) {
    msg::RobotState state;
    DecoderCommand command;
    {
      std::unique_lock lock(inbox_.mutex);
      const Wait w = wait_for_state(lock, [this] { return !inbox_.in_order.empty(); });
      if (w == Wait::Lost) return state_lost();
      if (w == Wait::Stopped) break;
      state = std::move(inbox_.in_order.front());
      inbox_.in_order.pop_front();
      if (cfg_.use_decoder && cfg_.command_clock == CommandClock::Eeg &&
          !wait_for_decoder(lock, state.source_time_ns()))
        break;
      command = take_inputs_locked(state.source_time_ns());
    }
    if (const std::optional<int> rc = step(state, command)) return *rc;
  }
  return 0;
}

template <class Ready>
ControllerNode::Wait ControllerNode::wait_for_state(std::unique_lock<std::mutex>& lock,
                                                    Ready ready) {
  const auto waiting_since = std::chrono::steady_clock::now();
  while (!ready()) {
    if (runtime::Shutdown::requested()) return Wait::Stopped;
    if (first_ && std::chrono::steady_clock::now() > start_deadline_) {
      throw std::runtime_error(
          "no robot state from '" + cfg_.robot_id +
          "' within controller.start_timeout_s = " + std::to_string(cfg_.start_timeout_s) + " s");
    }
    if (!first_ && std::chrono::steady_clock::now() - waiting_since >
                       std::chrono::duration<double>(cfg_.state_timeout_s)) {
      return Wait::Lost;
    }
    inbox_.cv.wait_for(lock, std::chrono::milliseconds(50));
  }
  return Wait::Ready;
}

// The decoder's outputs come in EEG-time order from one writer: once one is later than the tick,
// every command that belongs to the tick has arrived.
bool ControllerNode::wait_for_decoder(std::unique_lock<std::mutex>& lock, std::int64_t time_ns) {
  const auto since = std::chrono::steady_clock::now();
  while (inbox_.decoder_horizon_ns <= time_ns) {
    if (runtime::Shutdown::requested()) return false;
    if (std::chrono::steady_clock::now() - since >
        std::chrono::duration<double>(cfg_.decoder_timeout_s)) {
      throw std::runtime_error(fmt::format(
          "command_clock eeg: the decoder did not decide past t = {:.3f} s within "
          "controller.decoder_timeout_s = {} s (newest decoder output: {}); in lockstep the EEG "
          "source must run ahead of the controller status by more than "
          "controller.status_period_s + one decoder step",
          static_cast<double>(time_ns) * 1e-9, cfg_.decoder_timeout_s,
          inbox_.decoder_outputs == 0
              ? std::string("none")
              : fmt::format("t = {:.3f} s",
                            static_cast<double>(inbox_.decoder_horizon_ns) * 1e-9)));
    }
    inbox_.cv.wait_for(lock, std::chrono::milliseconds(50));
  }
  return true;
}

ControllerNode::DecoderCommand ControllerNode::take_inputs_locked(std::int64_t time_ns) {
  DecoderCommand command;
  const bool on_eeg_clock = cfg_.command_clock == CommandClock::Eeg;
  if (!inbox_.commands.empty() &&
      (!on_eeg_clock || inbox_.commands.front().source_time_ns <= time_ns)) {
    command = inbox_.commands.front();
    inbox_.commands.pop_front();
  }
  summary_.commands.decoder_p_plus = inbox_.decoder_p_plus;
  summary_.commands.decoder_status = inbox_.decoder_status;
  for (msg::OperatorAction a : inbox_.operator_actions) {
    switch (a) {
      case msg::OPERATOR_PAUSE:
        wbc_->request_pause();
        break;
      case msg::OPERATOR_RESUME:
      case msg::OPERATOR_START:
        wbc_->request_resume();
        break;
      case msg::OPERATOR_NEXT_STEP:
        wbc_->request_next_step();
        break;
      case msg::OPERATOR_STOP:
        runtime::Shutdown::request();
        break;
    }
  }
  inbox_.operator_actions.clear();
  return command;
}

int ControllerNode::state_lost() {
  spdlog::error(
      "robot state stream lost: no state for controller.state_timeout_s = {} s after t = {:.3f} s",
      cfg_.state_timeout_s, summary_.end_time);
  summary_.outcome = "state lost";
  return 1;
}

std::optional<int> ControllerNode::step(const msg::RobotState& state,
                                        const DecoderCommand& command) {
  ctx_.health.add_in();
  measure(state);
  in_.has_command = command.command != 0;
  in_.command = command.command;
  wbc_->update(in_, out_);
  account(command);
  publish_torques(state);
  ctx_.health.add_out();
  if (in_.time >= next_status_time_) {
    next_status_time_ = in_.time + cfg_.status_period_s;
    publish_status(state);
  }
  return end_of_run();
}

void ControllerNode::measure(const msg::RobotState& state) {
  std::string error;
  in_.time = static_cast<double>(state.source_time_ns()) * 1e-9;
  if (!dynamics::from_message(state, n_, in_.state, error)) {
    // The controller core holds the last torque on a non-finite state; a wrongly sized one is
    // answered the same way (the plant must not wait in lockstep).
    if (summary_.bad_states++ < 10) spdlog::warn("robot state {}: {}", state.step(), error);
    in_.state.joint_positions.setConstant(std::numeric_limits<double>::quiet_NaN());
  } else if (first_) {
    wbc_->check_initial_state(in_.state);  // throws: the plan does not start where the robot is
  }
  first_ = false;
  for (auto& f : in_.surface_force) f.setZero();
  const auto& contacts = state.contacts();
  if (surface_of_message_.size() != contacts.size()) {
    surface_of_message_.assign(contacts.size(), -1);
    for (std::size_t c = 0; c < contacts.size(); ++c) {
      const std::string name = contacts[c].surface().to_string();
      for (std::size_t i = 0; i < model_.surfaces.size(); ++i) {
        if (model_.surfaces[i].name == name) surface_of_message_[c] = static_cast<int>(i);
      }
    }
  }
  for (std::size_t c = 0; c < contacts.size(); ++c) {
    if (surface_of_message_[c] < 0) continue;
    const auto& f = contacts[c].force();
    in_.surface_force[static_cast<std::size_t>(surface_of_message_[c])] =
        Eigen::Vector3d(f[0], f[1], f[2]);
  }
}

// Counters for the summary, and the log lines a user follows a run by.
void ControllerNode::account(const DecoderCommand& command) {
  ++summary_.ticks;
  if (out_.qp.dampers_relaxed && summary_.relaxed++ < 10) {
    spdlog::warn(
        "t = {:.3f} s: QP infeasible with the collision dampers ({} iterations), solved without "
        "them",
        in_.time, out_.qp.iterations_relaxed_first);
  }
  if (out_.status != ControllerStatus::kOk && summary_.failures++ < 10) {
    spdlog::warn("t = {:.3f} s: {} (QP {}, {} iterations); the last torque is held", in_.time,
                 to_string(out_.status), qp::to_string(out_.qp.qp_status), out_.qp.iterations);
  }
  summary_.tick_sum_us += out_.tick_time * 1e6;
  summary_.tick_max_us = std::max(summary_.tick_max_us, out_.tick_time * 1e6);
  summary_.qp_iterations_max = std::max(summary_.qp_iterations_max, out_.qp.iterations);
  const FsmOutput& f = out_.fsm;
  if (f.command == CommandResult::Applied) {
    CommandCounts& c = summary_.commands;
    ++c.applied;
    c.last = command.command;
    ++(command.command > 0 ? c.up : c.down);
    c.last_source_time_ns = command.source_time_ns;
    c.last_eeg_publish_ns = command.eeg_publish_ns;
    c.last_p_plus = command.p_plus;
    pending_latency_eeg_ns_ = command.eeg_publish_ns;
    if (f.waypoint_status.clipped()) {
      ++summary_.commands.clipped;
      spdlog::info("command {:+d} clipped ({}): way-point height {:.3f} m instead of {:.3f} m",
                   command.command, waypoint_clip_name(f.waypoint_status.clip),
                   f.waypoint_status.height, f.waypoint_status.requested_height);
    }
  } else if (command.command != 0 && f.command != CommandResult::None) {
    spdlog::debug("command {:+d} {}", command.command, command_result_name(f.command));
  }
  if (f.contact_removed >= 0 || f.contact_added >= 0 || f.threshold_crossed) {
    std::string line =
        fmt::format("t = {:.3f} s: {} (plan state {}){}", in_.time, fsm_phase_name(f.phase),
                    f.target_state, f.forced ? ", forced by the operator" : "");
    spdlog::info("{}", line);
    if (summary_.transitions.size() < 1000) summary_.transitions.push_back(std::move(line));
  }
  if (f.stall_detected) {
    summary_.stall_report =
        fmt::format("moving link stalled {:.3f} m from its {} at t = {:.3f} s{}", f.stall_distance,
                    f.phase == FsmPhase::MoveToGoal ? "goal" : "way-point", in_.time,
                    out_.qp.scene_closest_link != nullptr
                        ? fmt::format(", held by the scene: {} is {:.3f} m from {}",
                                      *out_.qp.scene_closest_link, out_.qp.min_scene_distance,
                                      *out_.qp.scene_closest_body)
                        : std::string());
    spdlog::warn("{}", summary_.stall_report);
  }
}

void ControllerNode::publish_torques(const msg::RobotState& state) {
  for (std::size_t j = 0; j < n_; ++j)
    torque_msg_.torque()[j] = out_.qp.torque[static_cast<Eigen::Index>(j)];
  torque_msg_.answers_step(state.step());
  torque_msg_.source_time_ns(state.source_time_ns());
  torque_msg_.hold(out_.status != ControllerStatus::kOk);
  torque_msg_.publish_time_ns(common::wall_time_ns());
  torque_writer_.write(torque_msg_);
  // The torque that answers a way-point change ends the EEG-to-torque latency of its command.
  if (pending_latency_eeg_ns_ > 0) {
    auto& l = summary_.command_latency_us;
    if (l.size() < 100000)
      l.push_back(static_cast<double>(torque_msg_.publish_time_ns() - pending_latency_eeg_ns_) *
                  1e-3);
    pending_latency_eeg_ns_ = 0;
  }
}

void ControllerNode::publish_status(const msg::RobotState& state) {
  status_msg_.source_time_ns(state.source_time_ns());
  status_msg_.publish_time_ns(common::wall_time_ns());
  fill_status(out_, model_, summary_.commands, status_msg_);
  status_writer_.write(status_msg_);
}

std::optional<int> ControllerNode::end_of_run() {
  if (out_.balance.lost()) {
    // A fall ends the run at once: the plan cannot go on, and the user must hear why now.
    summary_.outcome = "fell";
    summary_.end_time = in_.time;
    summary_.fall_report = describe(out_.balance, model_);
    spdlog::error("robot fell: {}", summary_.fall_report);
    return 1;
  }
  if (out_.fsm.phase == FsmPhase::Done && summary_.done_time < 0.0) {
    summary_.done_time = in_.time;
    spdlog::info("plan '{}' done at t = {:.3f} s", plan_.plan_id, in_.time);
  }
  summary_.end_time = in_.time;
  if (cfg_.exit_after_done_s > 0 && summary_.done_time >= 0.0 &&
      in_.time >= summary_.done_time + cfg_.exit_after_done_s) {
    summary_.outcome = "done";
    return 0;
  }
  if (cfg_.give_up_after_s > 0 && summary_.done_time < 0.0 && in_.time >= cfg_.give_up_after_s) {
    summary_.outcome = out_.fsm.stalled ? "stalled" : "not done";
    return 1;
  }
  return std::nullopt;
}

void ControllerNode::finish() {
  if (summary_.outcome.empty()) summary_.outcome = summary_.done_time >= 0.0 ? "done" : "stopped";
  {
    std::lock_guard lock(inbox_.mutex);
    summary_.states_received = inbox_.states_received;
    summary_.states_dropped = inbox_.states_dropped;
    summary_.decoder_outputs = inbox_.decoder_outputs;
  }
  const FinalPose pose = final_pose(model_, in_.state, summary_.ticks > 0);
  spdlog::info("{}", run_summary_line(summary_, plan_.plan_id, out_.fsm.target_state,
                                      plan_.states.size(), pose));
  if (!summary_.stall_report.empty()) spdlog::info("stall: {}", summary_.stall_report);
  if (!summary_.fall_report.empty()) spdlog::info("fall: {}", summary_.fall_report);
  if (!cfg_.summary_file.empty()) {
    YAML::Node effective = dump_controller_node_config(cfg_);
    effective["dds"] = runtime::dump_dds_settings(ctx_.dds);
    write_run_summary(cfg_.summary_file, summary_, out_, pose,
                      runtime::config_summary_line(effective));
  }
  torque_writer_.wait_for_acknowledgments(0.5);
}

}  // namespace mindstep::controller
