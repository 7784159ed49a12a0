#include "planner/contact_planner_config.h"

#include <cmath>
#include <stdexcept>

namespace mindstep::planner {

void ContactPlannerConfig::validate() const {
  auto fail = [](const std::string& field, const std::string& value, const char* expected) {
    throw std::invalid_argument("ContactPlannerConfig." + field + " = " + value + ": expected " +
                                expected);
  };
  auto positive = [&](const char* field, double v) {
    if (!(v > 0.0) || !std::isfinite(v)) fail(field, std::to_string(v), "a finite value > 0");
  };
  auto nonnegative = [&](const char* field, double v) {
    if (!(v >= 0.0) || !std::isfinite(v)) fail(field, std::to_string(v), "a finite value >= 0");
  };
  if (robot_surfaces.empty()) fail("robot_surfaces", "[]", "at least one robot surface");
  if (max_contacts < 1) fail("max_contacts", std::to_string(max_contacts), ">= 1");
  if (samples_per_surface < 0) {
    fail("samples_per_surface", std::to_string(samples_per_surface), ">= 0");
  }
  positive("reach_scale", reach_scale);
  nonnegative("reach_slack", reach_slack);
  nonnegative("crouch", crouch);
  positive("step_length", step_length);
  if (!(heuristic_weight >= 1.0) || !std::isfinite(heuristic_weight)) {
    fail("heuristic_weight", std::to_string(heuristic_weight), "a finite value >= 1");
  }
  nonnegative("goal_tolerance", goal_tolerance);
  nonnegative("goal_yaw_tolerance", goal_yaw_tolerance);
  positive("grid_step", grid_step);
  nonnegative("polish_below", polish_below);
  nonnegative("edge_margin", edge_margin);
  nonnegative("com_lead", com_lead);
  nonnegative("hand_across_below", hand_across_below);
  if (max_posture_calls < 1) fail("max_posture_calls", std::to_string(max_posture_calls), ">= 1");
  if (max_expansions < 1) fail("max_expansions", std::to_string(max_expansions), ">= 1");
  for (const auto& [name, yaw] : default_yaw) {
    if (!std::isfinite(yaw)) fail("default_yaw." + name, std::to_string(yaw), "a finite angle");
  }
  posture.validate();
}

}  // namespace mindstep::planner
