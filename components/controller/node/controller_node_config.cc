#include "controller/node/controller_node_config.h"

#include <stdexcept>

namespace mindstep::controller {

namespace {

std::filesystem::path input_path(common::ConfigNode& s, const char* key, bool required) {
  std::string p;
  if (required) {
    s.require(key, p);
  } else {
    s.get(key, p);
  }
  if (p.empty()) return {};
  std::filesystem::path out = p;
  // Inputs are relative to the configuration file (not to the working directory).
  if (out.is_relative() && s.file().front() != '<' && s.file() != "cli") {
    out = std::filesystem::path(s.file()).parent_path() / out;
  }
  return out;
}

}  // namespace

ControllerNodeConfig read_controller_node_config(common::ConfigNode& root) {
  ControllerNodeConfig c;
  auto s = root.child("controller");
  c.robot = input_path(s, "robot", true);
  c.scene = input_path(s, "scene", true);
  c.plan_file = input_path(s, "plan_file", false);
  s.get("robot_id", c.robot_id);
  s.get("controller_id", c.controller_id);
  std::string mode = "realtime";
  s.get("mode", mode);
  if (mode == "realtime") {
    c.mode = NodeTimeMode::RealTime;
  } else if (mode == "lockstep") {
    c.mode = NodeTimeMode::Lockstep;
  } else {
    throw common::ConfigError(s.where("mode") + "'" + mode + "': expected realtime or lockstep");
  }
  s.get("use_decoder", c.use_decoder);
  s.get("status_period_s", c.status_period_s);
  s.get("exit_after_done_s", c.exit_after_done_s);
  s.get("give_up_after_s", c.give_up_after_s);
  s.get("start_timeout_s", c.start_timeout_s);
  s.get("state_timeout_s", c.state_timeout_s);
  if (!(c.state_timeout_s > 0)) throw common::ConfigError(s.where("state_timeout_s") + "expected > 0");
  std::string summary;
  s.get("summary_file", summary);
  c.summary_file = summary;  // an output: relative to the working directory
  if (!(c.status_period_s > 0)) throw common::ConfigError(s.where("status_period_s") + "expected > 0");
  if (!(c.exit_after_done_s >= 0)) throw common::ConfigError(s.where("exit_after_done_s") + "expected >= 0");
  if (!(c.give_up_after_s >= 0)) throw common::ConfigError(s.where("give_up_after_s") + "expected >= 0");
  if (!(c.start_timeout_s > 0)) throw common::ConfigError(s.where("start_timeout_s") + "expected > 0");

  WholeBodyControllerConfig& core = c.core;
  if (s.has("waypoint")) {
    auto w = s.child("waypoint");
    w.get("height", core.fsm.waypoint.height);
    w.get("height_step", core.fsm.waypoint.height_step);
    w.get("min_height", core.fsm.waypoint.min_height);
    w.get("max_height", core.fsm.waypoint.max_height);
    w.get("threshold_fraction", core.fsm.waypoint.threshold_fraction);
    w.finish();
  }
  if (s.has("fsm")) {
    auto f = s.child("fsm");
    f.get("release_force", core.fsm.release_force);
    f.get("release_com_distance", core.fsm.release_com_distance);
    f.get("release_support_margin", core.fsm.release_support_margin);
    f.get("com_support_margin", core.fsm.com_support_margin);
    f.get("contact_force", core.fsm.contact_force);
    f.get("contact_speed", core.fsm.contact_speed);
    f.get("touchdown_depth", core.fsm.touchdown_depth);
    f.get("touchdown_radius", core.fsm.touchdown_radius);
    f.get("touchdown_clearance", core.fsm.touchdown_clearance);
    f.get("touchdown_press_rate", core.fsm.touchdown_press_rate);
    f.get("touchdown_max_depth", core.fsm.touchdown_max_depth);
    f.get("confirm_time", core.fsm.confirm_time);
    f.get("stall_speed", core.fsm.stall_speed);
    f.get("stall_time", core.fsm.stall_time);
    f.get("stall_distance", core.fsm.stall_distance);
    f.finish();
  }
  if (s.has("shaper")) {
    auto r = s.child("shaper");
    r.get("com_bandwidth", core.shaper.com_bandwidth);
    r.get("com_max_speed", core.shaper.com_max_speed);
    r.get("com_max_acceleration", core.shaper.com_max_acceleration);
    r.get("posture_bandwidth", core.shaper.posture_bandwidth);
    r.get("moving_bandwidth", core.shaper.moving_bandwidth);
    r.get("moving_max_speed", core.shaper.moving_max_speed);
    r.get("moving_max_acceleration", core.shaper.moving_max_acceleration);
    r.get("release_progress", core.shaper.release_progress);
    r.finish();
  }
  if (s.has("qp")) {
    auto q = s.child("qp");
    q.get("com_weight", core.qp.com_weight);
    q.get("com_kp", core.qp.com_kp);
    q.get("com_kd", core.qp.com_kd);
    q.get("moving_weight", core.qp.moving_weight);
    q.get("moving_position_kp", core.qp.moving_position_kp);
    q.get("moving_position_kd", core.qp.moving_position_kd);
    q.get("moving_orientation_kp", core.qp.moving_orientation_kp);
    q.get("moving_orientation_kd", core.qp.moving_orientation_kd);
    q.get("base_orientation_weight", core.qp.base_orientation_weight);
    q.get("posture_weight", core.qp.posture_weight);
    q.get("posture_kp", core.qp.posture_kp);
    q.get("posture_kd", core.qp.posture_kd);
    q.get("contact_damping", core.qp.contact_damping);
    q.get("contact_tilt_gain", core.qp.contact_tilt_gain);
    q.get("friction_margin", core.qp.friction_margin);
    q.get("torque_limit_fraction", core.qp.torque_limit_fraction);
    q.get("self_collision_avoidance", core.qp.self_collision_avoidance);
    q.get("scene_collision_avoidance", core.qp.scene_collision_avoidance);
    q.finish();
  }
  s.get("upright_base", core.upright_base);
  s.finish();
  try {
    core.validate();
  } catch (const std::invalid_argument& e) {
    throw common::ConfigError(s.where() + e.what());
  }
  return c;
}

}  // namespace mindstep::controller
