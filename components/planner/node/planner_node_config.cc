#include "planner/node/planner_node_config.h"

#include <stdexcept>

namespace mindstep::planner {

PlannerNodeConfig read_planner_node_config(common::ConfigNode& root) {
  PlannerNodeConfig c;
  common::ConfigNode s = root.child("planner");
  common::load_fields(s, [&](auto* a) { c.Serialize(a); });
  try {
    c.search.validate();
  } catch (const std::invalid_argument& e) {
    throw common::ConfigError(s.child("search").where() + e.what());
  }
  return c;
}

std::string planner_node_config_keys() {
  return common::list_fields("planner", [](auto* a) {
    PlannerNodeConfig c;
    c.Serialize(a);
  });
}

YAML::Node dump_planner_node_config(const PlannerNodeConfig& config) {
  PlannerNodeConfig c = config;
  return common::dump_fields(
      [&](auto* a) { a->Section("planner", "", [&](auto* s) { c.Serialize(s); }); });
}

}  // namespace mindstep::planner
