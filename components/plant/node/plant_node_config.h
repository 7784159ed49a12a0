#pragma once
// Configuration shared by the plant process (section `plant`) and the hold (test torque) process
// (section `hold`); each section's fields are declared once, in SerializePlant / SerializeHold.

#include <filesystem>
#include <string>
#include <vector>

#include "common/config.h"
#include "common/config_archive.h"
#include "plant/external_push.h"

namespace mindstep::plant {

enum class TimeMode { RealTime, Lockstep };

inline const common::Choices<TimeMode> kTimeModes{
    {{"realtime", TimeMode::RealTime}, {"lockstep", TimeMode::Lockstep}}};

/// One entry of `plant.pushes`.
template <class Archive>
void Serialize(Archive* a, ExternalPush& p) {
  a->Visit("link", &p.link, "URDF link name", common::Required{});
  a->Visit("start_s", &p.start_s, "start, s of simulated time", common::Required{});
  a->Visit("duration_s", &p.duration_s, "length of the window, s (rounded to whole steps)",
           common::Required{});
  a->Visit("force_n", &p.force_n, "[fx, fy, fz], N, world frame", common::Required{});
  a->Visit("point", &p.point_m, "[x, y, z], m, link frame (default: the link origin)");
}

struct PlantNodeConfig {
  std::filesystem::path robot;  ///< robot manifest (models/<robot>/robot.yaml)
  std::filesystem::path scene;  ///< scene file (models/scenes/<scene>.yaml)
  std::string robot_id = "hrp2";
  TimeMode mode = TimeMode::RealTime;
  double duration_s = 0.0;         ///< simulated time to run; 0: until stopped
  double torque_timeout_s = 10.0;  ///< lockstep: give up when no torque answers a state this long
  double start_timeout_s = 30.0;   ///< wait this long for a torque publisher to match, then (real
                                   ///< time) for its first torque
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

  /// The `plant` section.
  template <class Archive>
  void SerializePlant(Archive* a) {
    using common::Range;
    a->Visit(MINDSTEP_NVP(robot), "robot manifest", common::Required{}, common::InputPath{});
    a->Visit(MINDSTEP_NVP(scene), "scene file", common::Required{}, common::InputPath{});
    a->Visit(MINDSTEP_NVP(robot_id), "key of the robot-state and torque samples");
    a->Visit(MINDSTEP_NVP(mode), "time mode", kTimeModes);
    a->Visit(MINDSTEP_NVP(start_timeout_s),
             "wait this long for a torque publisher, then for its first torque, s");
    a->Visit(MINDSTEP_NVP(duration_s), "simulated time to run, s; 0: until stopped",
             Range::at_least(0));
    a->Visit(MINDSTEP_NVP(torque_timeout_s),
             "lockstep: give up when no torque answers a state this long, s", Range::above(0));
    a->Visit(MINDSTEP_NVP(final_state_file),
             "final state written at the end (working directory); empty: none");
    a->Visit(MINDSTEP_NVP(record_file), "run recording CSV (working directory); empty: none");
    a->Visit(MINDSTEP_NVP(record_every), "one recorded row every this many steps",
             Range::at_least(1));
    a->Visit(MINDSTEP_NVP(pushes), "external pushes");
  }

  /// The `hold` section.
  template <class Archive>
  void SerializeHold(Archive* a) {
    a->Visit(MINDSTEP_NVP(robot), "robot manifest", common::Required{}, common::InputPath{});
    a->Visit(MINDSTEP_NVP(robot_id), "key of the robot-state and torque samples");
    a->Visit(MINDSTEP_NVP(mode), "time mode", kTimeModes);
    a->Visit(MINDSTEP_NVP(start_timeout_s), "wait this long for the first robot state, s");
    a->Visit("surfaces", &hold_surfaces, "robot surfaces that hold the posture");
    a->Visit("kp_max", &hold_kp_max, "largest joint stiffness, N·m/rad", common::Range::above(0));
  }
};

/// Reads section `section` ("plant" or "hold"); paths are relative to the configuration file.
PlantNodeConfig read_plant_node_config(common::ConfigNode& root, const std::string& section);

/// Every key of section `section` ("plant" or "hold") with its default and doc string.
std::string plant_node_config_keys(const std::string& section);

/// The effective section `section` as YAML, `{<section>: {...}}`.
YAML::Node dump_plant_node_config(const PlantNodeConfig& config, const std::string& section);

/// "realtime" / "lockstep".
TimeMode parse_time_mode(const std::string& text, const common::ConfigNode& where);

}  // namespace mindstep::plant
