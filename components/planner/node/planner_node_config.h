#pragma once
// Configuration of the planner process (YAML section "planner"), read strictly; its fields are
// declared once, in the Serialize functions below (loading, --help and the dump come from them).

#include <filesystem>
#include <string>

#include "common/config.h"
#include "common/config_archive.h"
#include "planner/contact_planner.h"

namespace mindstep::planner {

/// `planner.search`: the contact-transition search and the posture generator's margins.
template <class Archive>
void Serialize(Archive* a, ContactPlannerConfig& p) {
  a->Visit("max_posture_calls", &p.max_posture_calls, "budget: posture-generator calls per query");
  a->Visit("max_expansions", &p.max_expansions, "budget: expanded (validated) states");
  a->Visit("samples_per_surface", &p.samples_per_surface,
           "random placements per (robot, scene) surface pair");
  a->Visit("seed", &p.seed, "seed of the placement sampler");
  a->Visit("max_contacts", &p.max_contacts, "simultaneous contacts at most");
  a->Visit("robot_surfaces", &p.robot_surfaces, "robot surfaces the search may place");
  a->Visit("goal_tolerance", &p.goal_tolerance,
           "a goal contact is reached within this of its placement, m");
  a->Visit("goal_yaw_tolerance", &p.goal_yaw_tolerance, "... and within this yaw, rad");
  a->Visit("heuristic_weight", &p.heuristic_weight, "weighted A*: f = g + w h");
  a->Visit("step_length", &p.step_length,
           "a contact moves at most this far per remove + add (heuristic), m");
  a->Visit("reach_scale", &p.reach_scale, "scale of the reach estimate");
  a->Visit("reach_slack", &p.reach_slack, "slack of the reach estimate, m");
  a->Visit("crouch", &p.crouch, "crouch of the reach estimate");
  a->Visit("grid_step", &p.grid_step, "grid of the goal-directed candidate search, m");
  a->Visit("polish_below", &p.polish_below,
           "re-solve with stiff contact weights below this margin, m");
  a->Visit("edge_margin", &p.edge_margin,
           "a placement keeps its surface this far inside the scene surface, m");
  a->Visit("com_lead", &p.com_lead,
           "a weight shift before a step leads the CoM this far toward it, m");
  // The posture generator's margins: how far inside each support the contact forces act (the
  // CoM of a one-foot posture at least that far inside the sole) and the collision margin.
  a->Visit("support_margin", &p.posture.support_margin,
           "contact forces act this far inside the supports, m");
  a->Visit("collision_margin", &p.posture.collision_margin,
           "pairs closer than this are penalized, m");
}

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

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit(MINDSTEP_NVP(robot), "robot manifest", common::InputPath{});
    a->Visit(MINDSTEP_NVP(scenes_dir), "folder of <scene>.yaml for the scene names of requests",
             common::InputPath{});
    a->Visit(MINDSTEP_NVP(output_file),
             "each plan written here (working directory); empty: not written");
    a->Visit(MINDSTEP_NVP(ack_timeout_s),
             "wait this long for the plan's readers to acknowledge it, s",
             common::Range::at_least(0));
    a->Visit(MINDSTEP_NVP(search), "contact-transition search");
  }
};

/// Reads the "planner" section: robot, scenes_dir, output_file, ack_timeout_s and "search"
/// (the keys of Serialize(Archive*, ContactPlannerConfig&)). Throws common::ConfigError naming
/// the key and the value.
PlannerNodeConfig read_planner_node_config(common::ConfigNode& root);

/// Every key of the `planner:` section with its default and doc string (for --help).
std::string planner_node_config_keys();

/// The effective `planner:` section as YAML, `{planner: {...}}`.
YAML::Node dump_planner_node_config(const PlannerNodeConfig& config);

}  // namespace mindstep::planner
