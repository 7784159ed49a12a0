#pragma once
// Configuration of the mindstep-controller process (the `controller:` section). Everything the
// whole-body controller core takes (FSM thresholds, way-point h and δh of eq. 8–9, QP weights and
// gains) can be set here; what is absent keeps the core's default.

#include <filesystem>
#include <string>

#include "common/config.h"
#include "controller/whole_body_controller.h"

namespace mindstep::controller {

enum class NodeTimeMode { RealTime, Lockstep };

struct ControllerNodeConfig {
  std::filesystem::path robot;      ///< robot manifest
  std::filesystem::path scene;      ///< scene file
  std::filesystem::path plan_file;  ///< contact plan file; empty: wait for the planner's topic
  std::string robot_id = "hrp2";
  std::string controller_id = "controller";
  NodeTimeMode mode = NodeTimeMode::RealTime;
  /// Subscribe the decoder's output and apply its c_t to the way-point (eq. 9).
  bool use_decoder = true;
  /// ControllerStatus publication period, s (robot time).
  double status_period_s = 0.01;
  /// After the plan is done, hold for this long (robot time, s) and exit 0 with the summary;
  /// 0: run until stopped.
  double exit_after_done_s = 2.0;
  /// Give up (exit 1 with the summary) when the plan is not done after this robot time, s
  /// (0: never). A stalled step (Figure 9) is reported when it ends the run.
  double give_up_after_s = 0.0;
  /// How long to wait for the first robot state (and the plan), s.
  double start_timeout_s = 30.0;
  /// After the first state: the robot-state stream counts as lost (exit 1 with the summary) when
  /// no state arrives for this long, s (wall clock).
  double state_timeout_s = 5.0;
  /// Written at the end: outcome, timings and the final measured pose (key: value lines).
  std::filesystem::path summary_file;
  WholeBodyControllerConfig core;
};

/// Reads and checks the `controller:` section; errors name the file and key.
ControllerNodeConfig read_controller_node_config(common::ConfigNode& root);

}  // namespace mindstep::controller
