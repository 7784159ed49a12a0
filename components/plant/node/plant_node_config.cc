#include "plant/node/plant_node_config.h"

namespace mindstep::plant {

TimeMode parse_time_mode(const std::string& text, const common::ConfigNode& where) {
  if (text == "realtime") return TimeMode::RealTime;
  if (text == "lockstep") return TimeMode::Lockstep;
  throw common::ConfigError(where.where("mode") + "'" + text + "': expected realtime or lockstep");
}

PlantNodeConfig read_plant_node_config(common::ConfigNode& root, const std::string& section) {
  PlantNodeConfig c;
  auto s = root.child(section);
  auto path = [&](const char* key, std::filesystem::path& out, bool required) {
    std::string p;
    if (required) {
      s.require(key, p);
    } else {
      s.get(key, p);
    }
    if (p.empty()) return;
    out = p;
    if (out.is_relative() && s.file().front() != '<' && s.file() != "cli") {
      out = std::filesystem::path(s.file()).parent_path() / out;
    }
  };
  path("robot", c.robot, true);
  if (section == "plant") path("scene", c.scene, true);
  s.get("robot_id", c.robot_id);
  std::string mode = "realtime";
  s.get("mode", mode);
  c.mode = parse_time_mode(mode, s);
  s.get("start_timeout_s", c.start_timeout_s);
  if (section == "plant") {
    s.get("duration_s", c.duration_s);
    s.get("torque_timeout_s", c.torque_timeout_s);
    std::string f;
    s.get("final_state_file", f);
    c.final_state_file = f;  // an output: relative to the working directory
    std::string r;
    s.get("record_file", r);
    c.record_file = r;
    s.get("record_every", c.record_every);
    if (c.record_every < 1) throw common::ConfigError(s.where("record_every") + "expected >= 1");
    if (c.duration_s < 0) throw common::ConfigError(s.where("duration_s") + "expected >= 0");
    if (c.torque_timeout_s <= 0) throw common::ConfigError(s.where("torque_timeout_s") + "expected > 0");
  } else {
    s.get("surfaces", c.hold_surfaces);
    s.get("kp_max", c.hold_kp_max);
    if (c.hold_kp_max <= 0) throw common::ConfigError(s.where("kp_max") + "expected > 0");
  }
  s.finish();
  return c;
}

}  // namespace mindstep::plant
