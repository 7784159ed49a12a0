#pragma once
// The controller process's node: its DDS readers and writers, the plan it executes, and the loop
// that answers every robot state it takes with joint torques (paper §3). The algorithm is
// controller::WholeBodyController; this class only moves messages in and out of it.

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

#include "controller/node/controller_node_config.h"
#include "controller/node/controller_run_summary.h"
#include "controller/node/controller_status_message.h"
#include "controller/whole_body_controller.h"
#include "mindstep/msg/ContactPlanPubSubTypes.h"
#include "mindstep/msg/ControllerStatusPubSubTypes.h"
#include "mindstep/msg/DecoderOutputPubSubTypes.h"
#include "mindstep/msg/JointTorquesPubSubTypes.h"
#include "mindstep/msg/OperatorCommandPubSubTypes.h"
#include "mindstep/msg/RobotStatePubSubTypes.h"
#include "plan/contact_plan.h"
#include "robot/robot_model.h"
#include "robot/scene.h"
#include "runtime/component_main.h"
#include "runtime/heartbeat.h"
#include "runtime/reader.h"
#include "runtime/writer.h"

namespace mindstep::controller {

class ControllerNode {
 public:
  /// Loads the model and scene, creates the DDS entities and, without a plan file, sends the
  /// planner its PlanRequest.
  ControllerNode(runtime::ComponentContext& ctx, ControllerNodeConfig cfg);

  /// Gets the plan, runs the lockstep or the real-time loop until the run ends, then writes the
  /// summary. Returns the process exit code.
  int run();

 private:
  // Everything the DDS callbacks hand to the control thread.
  /// A decoder output with c_t != 0, with the times that place and measure it.
  struct DecoderCommand {
    int command = 0;
    std::int64_t source_time_ns = 0;  // EEG time of the decision
    std::int64_t eeg_publish_ns = 0;  // publication of the EEG chunk behind it
    double p_plus = 0.5;
  };
  struct Inbox {
    std::mutex mutex;
    std::condition_variable cv;
    std::optional<msg::RobotState> latest;  // real time: the newest state not yet answered
    std::deque<msg::RobotState> in_order;   // lockstep: every state not yet answered
    std::deque<DecoderCommand> commands;    // not yet applied, in arrival (= EEG time) order
    // The newest decoder output: its EEG time (the decoder has decided everything up to it),
    // P(k = +1) and status.
    std::int64_t decoder_horizon_ns = std::numeric_limits<std::int64_t>::min();
    double decoder_p_plus = 0.5;
    int decoder_status = -1;
    std::deque<msg::OperatorAction> operator_actions;
    std::optional<msg::ContactPlan> plan;
    std::uint64_t states_received = 0, states_dropped = 0, decoder_outputs = 0;
  };
  enum class Wait { Ready, Stopped, Lost };

  void on_state(const msg::RobotState& s);
  void request_plan();
  /// False when a stop was requested before the planner answered.
  bool acquire_plan();
  void start_execution();

  // The two loops differ in which state they answer; both end through step()'s verdict.
  int run_realtime();
  int run_lockstep();
  /// Waits (inbox mutex held) until `ready()`, a stop request or a timeout.
  template <class Ready>
  Wait wait_for_state(std::unique_lock<std::mutex>& lock, Ready ready);
  void on_decoder_output(const msg::DecoderOutput& d);
  /// command_clock eeg, inbox mutex held: waits until the decoder has decided past `time_ns`;
  /// false on a stop request. Throws when the decoder does not within decoder_timeout_s.
  bool wait_for_decoder(std::unique_lock<std::mutex>& lock, std::int64_t time_ns);
  /// With the inbox mutex held: applies operator actions and takes the next decoder command (on
  /// the EEG clock: the first one decided at or before `time_ns`).
  DecoderCommand take_inputs_locked(std::int64_t time_ns);
  int state_lost();

  /// One control tick on `state`; returns the exit code when the tick ends the run.
  std::optional<int> step(const msg::RobotState& state, const DecoderCommand& command);
  void measure(const msg::RobotState& state);
  void account(const DecoderCommand& command);
  void publish_torques(const msg::RobotState& state);
  void publish_status(const msg::RobotState& state);
  std::optional<int> end_of_run();
  void finish();

  runtime::ComponentContext& ctx_;
  const ControllerNodeConfig cfg_;
  const robot::RobotModel model_;
  const robot::Scene scene_;
  const std::size_t n_;
  const bool lockstep_;
  // A double count: controller.start_timeout_s has no upper bound, and an integer time point
  // would overflow on a huge one.
  std::chrono::time_point<std::chrono::steady_clock, std::chrono::duration<double>> start_deadline_;

  Inbox inbox_;  // before the readers, whose callbacks write it
  runtime::Participant participant_;
  runtime::HeartbeatPublisher heartbeat_;
  runtime::Writer<msg::JointTorquesPubSubType> torque_writer_;
  runtime::Writer<msg::ControllerStatusPubSubType> status_writer_;
  runtime::Reader<msg::RobotStatePubSubType> state_reader_;
  std::optional<runtime::Reader<msg::DecoderOutputPubSubType>> decoder_reader_;
  runtime::Reader<msg::OperatorCommandPubSubType> operator_reader_;
  std::optional<runtime::Reader<msg::ContactPlanPubSubType>> plan_reader_;
  std::optional<runtime::Writer<msg::PlanRequestPubSubType>> request_writer_;

  plans::ContactPlan plan_;
  std::unique_ptr<WholeBodyController> wbc_;
  WholeBodyControllerInput in_;
  WholeBodyControllerOutput out_;
  std::vector<int> surface_of_message_;  // message contact index -> robot surface index (cached)
  msg::JointTorques torque_msg_;
  msg::ControllerStatus status_msg_;
  RunSummary summary_;
  double next_status_time_ = 0.0;
  std::int64_t pending_latency_eeg_ns_ = 0;  // an applied command awaiting its torque (latency)
  bool first_ = true;
};

}  // namespace mindstep::controller
