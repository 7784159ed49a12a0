#include "plant/node/plant_node_config.h"

#include <stdexcept>

namespace mindstep::plant {

namespace {

Eigen::Vector3d read_vector3(common::ConfigNode& node, const std::string& key,
                             const Eigen::Vector3d& fallback) {
  std::vector<double> v;
  node.get(key, v);
  if (!node.has(key)) return fallback;
  if (v.size() != 3) {
    throw common::ConfigError(node.where(key) + std::to_string(v.size()) +
                              " numbers (expected [x, y, z])");
  }
  return {v[0], v[1], v[2]};
}

ExternalPush read_push(common::ConfigNode& node) {
  // Unknown keys first (a misspelt "force" is reported as such, not as a missing force_n).
  for (const char* key : {"link", "start_s", "duration_s", "force_n", "point"}) {
    YAML::Node ignored;
    node.get(key, ignored);  // registers the key; read with its type below
  }
  node.finish();
  ExternalPush p;
  node.require("link", p.link);
  node.require("start_s", p.start_s);
  node.require("duration_s", p.duration_s);
  if (!node.has("force_n")) throw common::ConfigError(node.where("force_n") + "missing required key");
  p.force_n = read_vector3(node, "force_n", Eigen::Vector3d::Zero());
  p.point_m = read_vector3(node, "point", Eigen::Vector3d::Zero());
  try {
    p.validate(node.file() + ": " + node.path());
  } catch (const std::invalid_argument& e) {
    throw common::ConfigError(e.what());
  }
  return p;
}

}  // namespace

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
    for (common::ConfigNode& p : s.children("pushes")) c.pushes.push_back(read_push(p));
  } else {
    s.get("surfaces", c.hold_surfaces);
    s.get("kp_max", c.hold_kp_max);
    if (c.hold_kp_max <= 0) throw common::ConfigError(s.where("kp_max") + "expected > 0");
  }
  s.finish();
  c.origin = s.file() + ": " + s.path();
  return c;
}

}  // namespace mindstep::plant
