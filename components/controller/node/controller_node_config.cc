#include "controller/node/controller_node_config.h"

#include <stdexcept>

namespace mindstep::controller {

ControllerNodeConfig read_controller_node_config(common::ConfigNode& root) {
  ControllerNodeConfig c;
  common::ConfigNode s = root.child("controller");
  common::load_fields(s, [&](auto* a) { c.Serialize(a); });
  if (c.command_clock == CommandClock::Eeg && c.mode != NodeTimeMode::Lockstep) {
    throw common::ConfigError(s.where("command_clock") +
                              "eeg needs controller.mode lockstep (in real time a command acts "
                              "when it arrives)");
  }
  try {
    c.core.validate();
  } catch (const std::invalid_argument& e) {
    throw common::ConfigError(s.where() + e.what());
  }
  return c;
}

std::string controller_node_config_keys() {
  return common::list_fields("controller", [](auto* a) {
    ControllerNodeConfig c;
    c.Serialize(a);
  });
}

YAML::Node dump_controller_node_config(const ControllerNodeConfig& config) {
  ControllerNodeConfig c = config;
  return common::dump_fields(
      [&](auto* a) { a->Section("controller", "", [&](auto* s) { c.Serialize(s); }); });
}

}  // namespace mindstep::controller
