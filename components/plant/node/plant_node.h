#pragma once
// The plant process's node: the Simbody plant at 1 kHz behind the robot's topics.
// Real-time mode: wall-clock paced, zero-order hold on the last torque, late and missing torque
// samples counted. Lockstep mode: state k is published, the step waits for the torque answering
// it, then advances; as fast as the machine allows and bit-reproducible.

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <optional>

#include "mindstep/msg/JointTorquesPubSubTypes.h"
#include "mindstep/msg/RobotStatePubSubTypes.h"
#include "plant/node/plant_node_config.h"
#include "plant/node/run_record.h"
#include "plant/node/torque_inbox.h"
#include "plant/plant_simulation.h"
#include "robot/robot_model.h"
#include "robot/scene.h"
#include "runtime/component_main.h"
#include "runtime/heartbeat.h"
#include "runtime/participant.h"
#include "runtime/reader.h"
#include "runtime/writer.h"

namespace mindstep::plant {

class PlantNode {
 public:
  /// Loads the model and scene, builds the simulation with its pushes (a bad push is a
  /// common::ConfigError) and creates the DDS endpoints of `cfg.mode`.
  PlantNode(runtime::ComponentContext& ctx, PlantNodeConfig cfg);

  /// Waits for a torque publisher, runs until plant.duration_s or a stop request, then reports;
  /// returns the exit code.
  int run();

 private:
  bool wait_for_match();  // false: stop requested
  void open_record();
  void run_lockstep();
  bool wait_for_answer(std::uint64_t k);  // false: stop requested
  bool run_realtime();                    // false: stopped before the first torque
  bool wait_for_first_torque();           // false: stop requested
  void take_torque();
  void step();
  void publish();
  void report(double wall_s);

  runtime::ComponentContext& ctx_;
  const PlantNodeConfig cfg_;
  const robot::RobotModel model_;
  const robot::Scene scene_;
  // On the heap: PlantSimulation cannot move, and its pushes must be set (a bad one is a
  // configuration error) before the DDS endpoints below exist.
  const std::unique_ptr<PlantSimulation> sim_;
  const Eigen::Index joints_;
  const bool lockstep_;
  runtime::Participant participant_;
  runtime::HeartbeatPublisher heartbeat_;
  runtime::Writer<msg::RobotStatePubSubType> state_writer_;
  TorqueInbox inbox_;
  const std::uint64_t total_steps_;
  msg::RobotState state_msg_;
  Eigen::VectorXd tau_;
  std::uint64_t missing_ = 0, late_ = 0, saturated_ = 0;
  double step_sum_us_ = 0.0, step_max_us_ = 0.0;  // cost of the simulation steps
  std::optional<RunRecord> record_;

  // Last: its callback uses the inbox, so it is destroyed first.
  runtime::Reader<msg::JointTorquesPubSubType> torque_reader_;
};

}  // namespace mindstep::plant
