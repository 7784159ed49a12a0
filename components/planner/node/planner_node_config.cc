#include "planner/node/planner_node_config.h"

#include <cstdint>
#include <stdexcept>

namespace mindstep::planner {

PlannerNodeConfig read_planner_node_config(common::ConfigNode& root) {
  PlannerNodeConfig c;
  auto s = root.child("planner");
  // Inputs next to the configuration file; outputs relative to the working directory.
  auto input_path = [&](const char* key, std::filesystem::path& out) {
    std::string p;
    s.get(key, p);
    if (p.empty()) return;
    out = p;
    if (out.is_relative() && s.file().front() != '<' && s.file() != "cli") {
      out = std::filesystem::path(s.file()).parent_path() / out;
    }
  };
  input_path("robot", c.robot);
  input_path("scenes_dir", c.scenes_dir);
  std::string output;
  s.get("output_file", output);
  c.output_file = output;
  s.get("ack_timeout_s", c.ack_timeout_s);
  if (!(c.ack_timeout_s >= 0.0)) {
    throw common::ConfigError(s.where("ack_timeout_s") + std::to_string(c.ack_timeout_s) +
                              ": expected >= 0");
  }
  auto q = s.child("search");
  ContactPlannerConfig& p = c.search;
  q.get("max_posture_calls", p.max_posture_calls);
  q.get("max_expansions", p.max_expansions);
  q.get("samples_per_surface", p.samples_per_surface);
  std::int64_t seed = static_cast<std::int64_t>(p.seed);
  q.get("seed", seed);
  if (seed < 0) throw common::ConfigError(q.where("seed") + std::to_string(seed) + ": expected >= 0");
  p.seed = static_cast<std::uint64_t>(seed);
  q.get("max_contacts", p.max_contacts);
  q.get("robot_surfaces", p.robot_surfaces);
  q.get("goal_tolerance", p.goal_tolerance);
  q.get("goal_yaw_tolerance", p.goal_yaw_tolerance);
  q.get("heuristic_weight", p.heuristic_weight);
  q.get("step_length", p.step_length);
  q.get("reach_scale", p.reach_scale);
  q.get("reach_slack", p.reach_slack);
  q.get("crouch", p.crouch);
  q.get("grid_step", p.grid_step);
  q.get("polish_below", p.polish_below);
  q.get("edge_margin", p.edge_margin);
  q.get("com_lead", p.com_lead);
  // The posture generator's margins: how far inside each support the contact forces act (the
  // CoM of a one-foot posture at least that far inside the sole) and the collision margin.
  q.get("support_margin", p.posture.support_margin);
  q.get("collision_margin", p.posture.collision_margin);
  q.finish();
  try {
    p.validate();
  } catch (const std::invalid_argument& e) {
    throw common::ConfigError(q.where() + e.what());
  }
  s.finish();
  return c;
}

}  // namespace mindstep::planner
