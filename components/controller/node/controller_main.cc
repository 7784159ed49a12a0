// mindstep-controller: the whole-body controller process (paper §3). It subscribes the robot
// state (from the Simbody plant or a robot driver), the decoder's output (c_t of eq. 7, applied
// to the way-point by eq. 9) and operator commands, executes a contact plan (a file, or the
// planner's transient-local topic), and answers every robot state with joint torques.
// Real-time mode answers the latest state (older ones are dropped: the plant holds the last
// torque); lockstep mode answers every state in order, which makes a run bit-reproducible.

#include <spdlog/spdlog.h>

#include <condition_variable>
#include <cstdio>
#include <deque>
#include <mutex>
#include <optional>

#include "common/clock.h"
#include "controller/node/controller_node_config.h"
#include "controller/whole_body_controller.h"
#include "dynamics/codec/robot_state_codec.h"
#include "mindstep/msg/ContactPlanPubSubTypes.h"
#include "mindstep/msg/ControllerStatusPubSubTypes.h"
#include "mindstep/msg/DecoderOutputPubSubTypes.h"
#include "mindstep/msg/JointTorquesPubSubTypes.h"
#include "mindstep/msg/OperatorCommandPubSubTypes.h"
#include "mindstep/msg/RobotStatePubSubTypes.h"
#include "plan/codec/contact_plan_codec.h"
#include "plan/contact_plan.h"
#include "robot/robot_model.h"
#include "robot/scene.h"
#include "runtime/component_main.h"
#include "runtime/heartbeat.h"
#include "runtime/reader.h"
#include "runtime/shutdown.h"
#include "runtime/writer.h"

using namespace mindstep;

namespace {

msg::FsmState fsm_state(const controller::FsmOutput& f) {
  if (f.paused) return msg::FSM_HOLD;
  if (f.stalled) return msg::FSM_STALLED;
  switch (f.phase) {
    case controller::FsmPhase::ShiftCom:
      return msg::FSM_SHIFT_COM;
    case controller::FsmPhase::MoveToWaypoint:
      return msg::FSM_MOVE_TO_WAYPOINT;
    case controller::FsmPhase::MoveToGoal:
      return msg::FSM_MOVE_TO_GOAL;
    case controller::FsmPhase::Done:
      return msg::FSM_DONE;
  }
  return msg::FSM_IDLE;
}

// Everything the DDS callbacks hand to the control thread.
struct Inbox {
  std::mutex mutex;
  std::condition_variable cv;
  std::deque<msg::RobotState> states;  // real time: at most the latest; lockstep: in order
  std::deque<int> commands;            // decoder c_t != 0 not yet applied, in arrival order
  std::deque<msg::OperatorAction> operator_actions;
  std::optional<msg::ContactPlan> plan;
  std::uint64_t states_received = 0, states_dropped = 0, decoder_outputs = 0;
};

struct Summary {
  std::string outcome;  // done | stalled | not done | stopped
  double done_time = -1.0;
  double end_time = 0.0;
  std::uint64_t ticks = 0, failures = 0, relaxed = 0, bad_states = 0, commands_applied = 0,
                commands_clipped = 0;
  double tick_mean_us = 0.0, tick_max_us = 0.0;
  int qp_iterations_max = 0;
  std::string stall_report;
};

void write_summary(const std::filesystem::path& file, const Summary& s,
                   const controller::WholeBodyControllerOutput& out, const Eigen::Vector3d& com,
                   const std::vector<std::string>& surfaces,
                   const std::vector<Eigen::Vector3d>& surface_positions,
                   const std::string& config_line) {
  FILE* f = std::fopen(file.c_str(), "w");
  if (f == nullptr) throw std::runtime_error(file.string() + ": cannot write the run summary");
  std::fprintf(f, "outcome: %s\ndone_time: %.6f\nend_time: %.6f\nplan_state: %d\n",
               s.outcome.c_str(), s.done_time, s.end_time, out.fsm.target_state);
  std::fprintf(f, "ticks: %llu\nfailures: %llu\nrelaxed: %llu\nbad_states: %llu\n",
               (unsigned long long)s.ticks, (unsigned long long)s.failures,
               (unsigned long long)s.relaxed, (unsigned long long)s.bad_states);
  std::fprintf(f, "commands_applied: %llu\ncommands_clipped: %llu\nwaypoint_height: %.6f\n",
               (unsigned long long)s.commands_applied, (unsigned long long)s.commands_clipped,
               out.fsm.waypoint_height);
  std::fprintf(f, "tick_mean_us: %.3f\ntick_max_us: %.3f\nqp_iterations_max: %d\n", s.tick_mean_us,
               s.tick_max_us, s.qp_iterations_max);
  std::fprintf(f, "com: [%.9g, %.9g, %.9g]\n", com.x(), com.y(), com.z());
  for (std::size_t i = 0; i < surfaces.size(); ++i) {
    const Eigen::Vector3d& p = surface_positions[i];
    std::fprintf(f, "surface_%s: [%.9g, %.9g, %.9g]\n", surfaces[i].c_str(), p.x(), p.y(), p.z());
  }
  if (!s.stall_report.empty()) std::fprintf(f, "stall: \"%s\"\n", s.stall_report.c_str());
  std::fprintf(f, "%s\n", config_line.c_str());
  std::fclose(f);
}

int run(runtime::ComponentContext& ctx) {
  const controller::ControllerNodeConfig cfg = controller::read_controller_node_config(ctx.config);
  ctx.config.finish();
  const robot::RobotModel model = robot::load_robot(cfg.robot);
  const robot::Scene scene = robot::load_scene(cfg.scene, model);
  const std::size_t n = model.actuated_joints.size();
  const bool lockstep = cfg.mode == controller::NodeTimeMode::Lockstep;

  runtime::Participant participant(ctx.dds, "controller");
  runtime::HeartbeatPublisher heartbeat(participant, "controller", ctx.health);
  runtime::Writer<msg::JointTorquesPubSubType> torque_writer(
      participant,
      lockstep ? runtime::topics::kJointTorquesLockstep : runtime::topics::kJointTorques);
  runtime::Writer<msg::ControllerStatusPubSubType> status_writer(
      participant, runtime::topics::kControllerStatus);
  Inbox inbox;
  runtime::Reader<msg::RobotStatePubSubType> state_reader(
      participant, lockstep ? runtime::topics::kRobotStateLockstep : runtime::topics::kRobotState,
      {[&](const msg::RobotState& s, const auto&) {
         if (s.robot_id().to_string() != cfg.robot_id) return;
         std::lock_guard lock(inbox.mutex);
         ++inbox.states_received;
         if (!lockstep && !inbox.states.empty()) {
           inbox.states.clear();  // real time: only the latest state is worth answering
           ++inbox.states_dropped;
         }
         inbox.states.push_back(s);
         inbox.cv.notify_all();
       },
       {},
       {}});
  std::optional<runtime::Reader<msg::DecoderOutputPubSubType>> decoder_reader;
  if (cfg.use_decoder) {
    decoder_reader.emplace(participant, runtime::topics::kDecoderOutput,
                           runtime::Reader<msg::DecoderOutputPubSubType>::Callbacks{
                               [&](const msg::DecoderOutput& d, const auto&) {
                                 std::lock_guard lock(inbox.mutex);
                                 ++inbox.decoder_outputs;
                                 if (d.command() != 0) inbox.commands.push_back(d.command());
                               },
                               {},
                               {}});
  }
  runtime::Reader<msg::OperatorCommandPubSubType> operator_reader(
      participant, runtime::topics::kOperatorCommand,
      {[&](const msg::OperatorCommand& c, const auto&) {
         const std::string target = c.target().to_string();
         if (target != "*" && target != ctx.name && target != cfg.controller_id) return;
         std::lock_guard lock(inbox.mutex);
         inbox.operator_actions.push_back(c.action());
       },
       {},
       {}});
  // Without a plan file the controller asks the planner: a PlanRequest (keyed by the controller
  // id) from the scene's initial contacts to the scene's goal, answered by the ContactPlan of the
  // same id (transient-local both ways, so start order does not matter).
  std::optional<runtime::Reader<msg::ContactPlanPubSubType>> plan_reader;
  std::optional<runtime::Writer<msg::PlanRequestPubSubType>> request_writer;
  if (cfg.plan_file.empty()) {
    plan_reader.emplace(participant, runtime::topics::kContactPlan,
                        runtime::Reader<msg::ContactPlanPubSubType>::Callbacks{
                            [&](const msg::ContactPlan& p, const auto&) {
                              if (p.plan_id().to_string() != cfg.controller_id) return;
                              std::lock_guard lock(inbox.mutex);
                              if (!inbox.plan) inbox.plan = p;  // the first answer is executed
                              inbox.cv.notify_all();
                            },
                            {},
                            {}});
    request_writer.emplace(participant, runtime::topics::kPlanRequest);
    msg::PlanRequest request;
    request.request_id(cfg.controller_id);
    request.scene(scene.name);
    request.use_scene_initial_state(true);
    request.publish_time_ns(common::wall_time_ns());
    request_writer->write(request);
  }

  // The plan: from its file, or the first one the planner publishes.
  plans::ContactPlan plan;
  const auto start_deadline =
      std::chrono::steady_clock::now() + std::chrono::duration<double>(cfg.start_timeout_s);
  if (!cfg.plan_file.empty()) {
    try {
      plan = plans::load_contact_plan(cfg.plan_file);
      plans::validate_contact_plan(plan, model, scene, cfg.plan_file.filename().string());
    } catch (const std::exception& e) {
      // A bad plan file is a configuration error (exit code 2), like a bad key.
      throw common::ConfigError(std::string("controller.plan_file: ") + e.what());
    }
  } else {
    spdlog::info("waiting for a contact plan on '{}'", runtime::topics::kContactPlan.name);
    std::unique_lock lock(inbox.mutex);
    while (!inbox.plan) {
      if (runtime::Shutdown::requested()) return 0;
      if (std::chrono::steady_clock::now() > start_deadline) {
        throw std::runtime_error("no contact plan received within controller.start_timeout_s = " +
                                 std::to_string(cfg.start_timeout_s) + " s");
      }
      inbox.cv.wait_for(lock, std::chrono::milliseconds(50));
    }
    plan = plans::plan_from_message(*inbox.plan);
    if (plan.states.empty()) {
      throw std::runtime_error("the planner returned no plan for '" + scene.name +
                               "': " + plan.report);
    }
    plans::validate_contact_plan(plan, model, scene, "planned '" + plan.plan_id + "'");
    spdlog::info("plan received from the planner: {} states{}", plan.states.size(),
                 plan.complete ? "" : " (partial)");
  }
  if (!plan.complete) {
    spdlog::warn("plan '{}' is partial (the planner did not reach the goal): {}", plan.plan_id,
                 plan.report);
  }
  controller::WholeBodyController wbc(plan, model, scene, cfg.core);
  controller::WholeBodyControllerInput in(model);
  controller::WholeBodyControllerOutput out = wbc.make_output();
  std::vector<int> surface_of_message;  // message contact index -> robot surface index (cached)
  spdlog::info("executing plan '{}' ({} states) on {} in {}, {} mode, decoder commands {}",
               plan.plan_id, plan.states.size(), model.name, scene.name,
               lockstep ? "lockstep" : "real-time", cfg.use_decoder ? "on" : "off");

  msg::JointTorques torque_msg;
  torque_msg.robot_id(cfg.robot_id);
  torque_msg.torque().resize(n);
  msg::ControllerStatus status_msg;
  status_msg.controller_id(cfg.controller_id);
  Summary summary;
  double tick_sum_us = 0.0;
  double next_status_time = 0.0;
  bool first = true;
  int last_command = 0;
  std::uint64_t commands_applied = 0, commands_clipped = 0;
  ctx.health.set_state(runtime::ComponentState::Running);

  int exit_code = 0;
  while (!runtime::Shutdown::requested()) {
    msg::RobotState state_msg;
    int command = 0;
    {
      std::unique_lock lock(inbox.mutex);
      const auto waiting_since = std::chrono::steady_clock::now();
      bool lost = false;
      while (inbox.states.empty() && !runtime::Shutdown::requested()) {
        if (first && std::chrono::steady_clock::now() > start_deadline) {
          throw std::runtime_error("no robot state from '" + cfg.robot_id +
                                   "' within controller.start_timeout_s = " +
                                   std::to_string(cfg.start_timeout_s) + " s");
        }
        if (!first && std::chrono::steady_clock::now() - waiting_since >
                          std::chrono::duration<double>(cfg.state_timeout_s)) {
          lost = true;
          break;
        }
        inbox.cv.wait_for(lock, std::chrono::milliseconds(50));
      }
      if (lost) {
        spdlog::error(
            "robot state stream lost: no state for controller.state_timeout_s = {} s after t = "
            "{:.3f} s",
            cfg.state_timeout_s, summary.end_time);
        summary.outcome = "state lost";
        exit_code = 1;
        break;
      }
      if (inbox.states.empty()) break;
      state_msg = std::move(inbox.states.front());
      inbox.states.pop_front();
      if (!inbox.commands.empty()) {
        command = inbox.commands.front();
        inbox.commands.pop_front();
      }
      for (msg::OperatorAction a : inbox.operator_actions) {
        switch (a) {
          case msg::OPERATOR_PAUSE:
            wbc.request_pause();
            break;
          case msg::OPERATOR_RESUME:
          case msg::OPERATOR_START:
            wbc.request_resume();
            break;
          case msg::OPERATOR_NEXT_STEP:
            wbc.request_next_step();
            break;
          case msg::OPERATOR_STOP:
            runtime::Shutdown::request();
            break;
        }
      }
      inbox.operator_actions.clear();
    }
    ctx.health.add_in();
    std::string error;
    in.time = static_cast<double>(state_msg.source_time_ns()) * 1e-9;
    if (!dynamics::from_message(state_msg, n, in.state, error)) {
      // The controller core holds the last torque on a non-finite state; a wrongly sized one is
      // answered the same way (the plant must not wait in lockstep).
      if (summary.bad_states++ < 10) spdlog::warn("robot state {}: {}", state_msg.step(), error);
      in.state.joint_positions.setConstant(std::numeric_limits<double>::quiet_NaN());
    } else if (first) {
      wbc.check_initial_state(in.state);  // throws: the plan does not start where the robot is
    }
    first = false;
    for (auto& f : in.surface_force) f.setZero();
    if (surface_of_message.size() != state_msg.contacts().size()) {
      surface_of_message.assign(state_msg.contacts().size(), -1);
      for (std::size_t c = 0; c < state_msg.contacts().size(); ++c) {
        const std::string name = state_msg.contacts()[c].surface().to_string();
        for (std::size_t i = 0; i < model.surfaces.size(); ++i) {
          if (model.surfaces[i].name == name) surface_of_message[c] = static_cast<int>(i);
        }
      }
    }
    for (std::size_t c = 0; c < state_msg.contacts().size(); ++c) {
      if (surface_of_message[c] < 0) continue;
      const auto& f = state_msg.contacts()[c].force();
      in.surface_force[static_cast<std::size_t>(surface_of_message[c])] =
          Eigen::Vector3d(f[0], f[1], f[2]);
    }
    in.has_command = command != 0;
    in.command = command;
    wbc.update(in, out);

    ++summary.ticks;
    if (out.qp.dampers_relaxed && summary.relaxed++ < 10) {
      spdlog::warn(
          "t = {:.3f} s: QP infeasible with the collision dampers ({} iterations), solved without "
          "them",
          in.time, out.qp.iterations_relaxed_first);
    }
    if (out.status != controller::ControllerStatus::kOk && summary.failures++ < 10) {
      spdlog::warn("t = {:.3f} s: {} (QP {}, {} iterations); the last torque is held", in.time,
                   controller::to_string(out.status), qp::to_string(out.qp.qp_status),
                   out.qp.iterations);
    }
    tick_sum_us += out.tick_time * 1e6;
    summary.tick_max_us = std::max(summary.tick_max_us, out.tick_time * 1e6);
    summary.qp_iterations_max = std::max(summary.qp_iterations_max, out.qp.iterations);
    if (out.fsm.command == controller::CommandResult::Applied) {
      ++commands_applied;
      last_command = command;
      if (out.fsm.waypoint_status.clipped()) {
        ++commands_clipped;
        spdlog::info("command {:+d} clipped ({}): way-point height {:.3f} m instead of {:.3f} m",
                     command, controller::waypoint_clip_name(out.fsm.waypoint_status.clip),
                     out.fsm.waypoint_status.height, out.fsm.waypoint_status.requested_height);
      }
    } else if (command != 0 && out.fsm.command != controller::CommandResult::None) {
      spdlog::debug("command {:+d} {}", command, controller::command_result_name(out.fsm.command));
    }
    if (out.fsm.contact_removed >= 0 || out.fsm.contact_added >= 0 || out.fsm.threshold_crossed) {
      spdlog::info("t = {:.3f} s: {} (plan state {}){}", in.time,
                   controller::fsm_phase_name(out.fsm.phase), out.fsm.target_state,
                   out.fsm.forced ? ", forced by the operator" : "");
    }
    if (out.fsm.stall_detected) {
      summary.stall_report = fmt::format(
          "moving link stalled {:.3f} m from its {} at t = {:.3f} s{}", out.fsm.stall_distance,
          out.fsm.phase == controller::FsmPhase::MoveToGoal ? "goal" : "way-point", in.time,
          out.qp.scene_closest_link != nullptr
              ? fmt::format(", held by the scene: {} is {:.3f} m from {}",
                            *out.qp.scene_closest_link, out.qp.min_scene_distance,
                            *out.qp.scene_closest_body)
              : std::string());
      spdlog::warn("{}", summary.stall_report);
    }

    for (std::size_t j = 0; j < n; ++j)
      torque_msg.torque()[j] = out.qp.torque[static_cast<Eigen::Index>(j)];
    torque_msg.answers_step(state_msg.step());
    torque_msg.source_time_ns(state_msg.source_time_ns());
    torque_msg.hold(out.status != controller::ControllerStatus::kOk);
    torque_msg.publish_time_ns(common::wall_time_ns());
    torque_writer.write(torque_msg);
    ctx.health.add_out();

    if (in.time >= next_status_time) {
      next_status_time = in.time + cfg.status_period_s;
      status_msg.source_time_ns(state_msg.source_time_ns());
      status_msg.publish_time_ns(common::wall_time_ns());
      status_msg.fsm_state(fsm_state(out.fsm));
      status_msg.plan_state_index(static_cast<std::uint32_t>(out.fsm.target_state));
      status_msg.moving_surface(
          out.fsm.moving_surface >= 0
              ? model.surfaces[static_cast<std::size_t>(out.fsm.moving_surface)].name
              : std::string());
      status_msg.waypoint({out.fsm.waypoint.x(), out.fsm.waypoint.y(), out.fsm.waypoint.z()});
      status_msg.waypoint_height(out.fsm.waypoint_height);
      status_msg.threshold_point(
          {out.fsm.threshold_point.x(), out.fsm.threshold_point.y(), out.fsm.threshold_point.z()});
      status_msg.threshold_normal({out.fsm.threshold_normal.x(), out.fsm.threshold_normal.y(),
                                   out.fsm.threshold_normal.z()});
      status_msg.com_error(out.qp.com_error);
      status_msg.link_position_error(out.qp.moving_position_error);
      status_msg.link_orientation_error(out.qp.moving_orientation_error);
      status_msg.posture_error(0.0);
      status_msg.solve_time_us(out.qp.solve_time * 1e6);
      status_msg.qp_iterations(static_cast<std::uint32_t>(out.qp.iterations));
      status_msg.qp_status(static_cast<std::int32_t>(out.qp.qp_status));
      status_msg.last_command(static_cast<std::int16_t>(last_command));
      status_msg.commands_applied(static_cast<std::uint32_t>(commands_applied));
      status_msg.commands_clipped(static_cast<std::uint32_t>(commands_clipped));
      status_writer.write(status_msg);
    }

    if (out.fsm.phase == controller::FsmPhase::Done && summary.done_time < 0.0) {
      summary.done_time = in.time;
      spdlog::info("plan '{}' done at t = {:.3f} s", plan.plan_id, in.time);
    }
    summary.end_time = in.time;
    if (cfg.exit_after_done_s > 0 && summary.done_time >= 0.0 &&
        in.time >= summary.done_time + cfg.exit_after_done_s) {
      summary.outcome = "done";
      break;
    }
    if (cfg.give_up_after_s > 0 && summary.done_time < 0.0 && in.time >= cfg.give_up_after_s) {
      summary.outcome = out.fsm.stalled ? "stalled" : "not done";
      exit_code = 1;
      break;
    }
  }
  if (summary.outcome.empty()) summary.outcome = summary.done_time >= 0.0 ? "done" : "stopped";
  summary.commands_applied = commands_applied;
  summary.commands_clipped = commands_clipped;
  summary.tick_mean_us = summary.ticks > 0 ? tick_sum_us / static_cast<double>(summary.ticks) : 0.0;

  // The final measured pose, by the controller's own kinematics of the last state.
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  std::vector<std::string> names;
  std::vector<Eigen::Vector3d> positions;
  if (summary.ticks > 0 && in.state.joint_positions.allFinite()) {
    dynamics::SimbodyRobot probe(model);
    probe.set_state(in.state);
    com = probe.center_of_mass();
    for (const robot::ContactSurface& s : model.surfaces) {
      names.push_back(s.name);
      positions.push_back((probe.link_pose(probe.link_index(s.frame)) * s.pose).translation());
    }
  }
  {
    std::lock_guard lock(inbox.mutex);
    spdlog::info(
        "summary: {} — plan '{}' state {}/{}, {} at t = {:.3f} s; {} ticks ({} failed, {} without "
        "dampers), tick mean {:.0f} us max "
        "{:.0f} us, QP iterations max {}; states received {} (dropped {}), decoder outputs {}, "
        "commands "
        "applied {} (clipped {}); CoM [{:.3f}, {:.3f}, {:.3f}] m",
        summary.outcome, plan.plan_id, out.fsm.target_state, plan.states.size() - 1,
        summary.done_time >= 0 ? "done" : "ended",
        summary.done_time >= 0 ? summary.done_time : summary.end_time, summary.ticks,
        summary.failures, summary.relaxed, summary.tick_mean_us, summary.tick_max_us,
        summary.qp_iterations_max, inbox.states_received, inbox.states_dropped,
        inbox.decoder_outputs, commands_applied, commands_clipped, com.x(), com.y(), com.z());
  }
  if (!summary.stall_report.empty()) spdlog::info("stall: {}", summary.stall_report);
  if (!cfg.summary_file.empty()) {
    YAML::Node effective = controller::dump_controller_node_config(cfg);
    effective["dds"] = runtime::dump_dds_settings(ctx.dds);
    write_summary(cfg.summary_file, summary, out, com, names, positions,
                  runtime::config_summary_line(effective));
  }
  torque_writer.wait_for_acknowledgments(0.5);
  return exit_code;
}

}  // namespace

int main(int argc, char** argv) {
  runtime::ComponentMain main{
      "controller", "Whole-body QP controller executing a contact plan", {}, run};
  main.config_keys = controller::controller_node_config_keys;
  main.effective_config = [](common::ConfigNode& root) {
    return controller::dump_controller_node_config(controller::read_controller_node_config(root));
  };
  return runtime::run_component(main, argc, argv);
}
