#pragma once
// Configuration shared by the plant process and the hold (test torque) process.

#include <filesystem>
#include <string>
#include <vector>

#include "common/config.h"
#include "plant/external_push.h"

namespace mindstep::plant {

enum class TimeMode { RealTime, Lockstep };

struct PlantNodeConfig {
  std::filesystem::path robot;  ///< robot manifest (models/<robot>/robot.yaml)
  std::filesystem::path scene;  ///< scene file (models/scenes/<scene>.yaml)
  std::string robot_id = "hrp2";
  TimeMode mode = TimeMode::RealTime;
  double duration_s = 0.0;          ///< simulated time to run; 0: until stopped
  double torque_timeout_s = 10.0;   ///< lockstep: give up when no torque answers a state this long
  double start_timeout_s = 30.0;    ///< wait this long for a torque publisher to match, then (real time) for its first torque
  std::filesystem::path final_state_file;  ///< written at the end ("" : not written)
  /// Run recording (CSV: t, base x y z, qw qx qy qz, joints in actuated order — the format
  /// mindstep-render --run reads), one row every `record_every` steps; "" : not recorded.
  std::filesystem::path record_file;
  int record_every = 10;
  /// External pushes, key `pushes` (plant only): a list of
  ///   {link: NAME, start_s: T, duration_s: D, force_n: [fx, fy, fz], point: [x, y, z]}
  /// a constant world-frame force (N) on a point of the link (link frame, m; optional, default
  /// the link origin) during [T, T + D) of simulated time, rounded to whole steps (impulse
  /// force_n * D, N·s). Times are >= 0, numbers finite; an unknown link is an error listing the
  /// robot's links (checked when the model is loaded). Example: deploy/config/plant_push.yaml.
  std::vector<ExternalPush> pushes;
  /// "<file>: <section>" of the configuration, to prefix errors found after loading the model.
  std::string origin;
  // hold process only
  std::vector<std::string> hold_surfaces{"LeftSole", "RightSole"};
  double hold_kp_max = 2000.0;
};

/// Reads section `section` ("plant" or "hold"); paths are relative to the configuration file.
PlantNodeConfig read_plant_node_config(common::ConfigNode& root, const std::string& section);

/// "realtime" / "lockstep".
TimeMode parse_time_mode(const std::string& text, const common::ConfigNode& where);

}  // namespace mindstep::plant
