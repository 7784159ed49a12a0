#pragma once
// Configuration of the planner process (YAML section "planner"), read strictly.

#include <filesystem>
#include <string>

#include "common/config.h"
#include "planner/contact_planner.h"

namespace mindstep::planner {

struct PlannerNodeConfig {
  /// Robot manifest; relative paths are taken from the configuration file's folder (from the
  /// working directory on the command line).
  std::filesystem::path robot = "models/hrp2/robot.yaml";
  /// Folder holding <scene>.yaml for the scene names of plan requests (same path rule).
  std::filesystem::path scenes_dir = "models/scenes";
  /// Where to write each plan (models/plans/README.md format), relative to the working
  /// directory; empty: not written.
  std::filesystem::path output_file;
  /// Seconds to wait for the plan's readers to acknowledge it after publishing.
  double ack_timeout_s = 2.0;
  ContactPlannerConfig search;
};

/// Reads the "planner" section: robot, scenes_dir, output_file, ack_timeout_s and "search"
/// (max_posture_calls, max_expansions, samples_per_surface, seed, max_contacts, robot_surfaces,
/// goal_tolerance, goal_yaw_tolerance, heuristic_weight, step_length, reach_scale, reach_slack, crouch,
/// grid_step, polish_below, and the posture generator's support_margin and collision_margin).
/// Throws common::ConfigError naming the key and the value.
PlannerNodeConfig read_planner_node_config(common::ConfigNode& root);

}  // namespace mindstep::planner
