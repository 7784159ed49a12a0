#include "plant/node/plant_node_config.h"

#include <stdexcept>

namespace mindstep::plant {

namespace {

template <class Archive>
void serialize_section(Archive* a, PlantNodeConfig& c, const std::string& section) {
  if (section == "plant") {
    c.SerializePlant(a);
  } else if (section == "hold") {
    c.SerializeHold(a);
  } else {
    throw std::invalid_argument("plant node configuration: unknown section '" + section +
                                "' (expected plant or hold)");
  }
}

}  // namespace

TimeMode parse_time_mode(const std::string& text, const common::ConfigNode& where) {
  for (const auto& [name, mode] : kTimeModes.names) {
    if (name == text) return mode;
  }
  throw common::ConfigError(where.where("mode") + "'" + text + "': expected " +
                            kTimeModes.describe());
}

PlantNodeConfig read_plant_node_config(common::ConfigNode& root, const std::string& section) {
  PlantNodeConfig c;
  common::ConfigNode s = root.child(section);
  common::load_fields(s, [&](auto* a) { serialize_section(a, c, section); });
  const std::string path = s.path();
  for (std::size_t i = 0; i < c.pushes.size(); ++i) {
    try {
      c.pushes[i].validate(s.file() + ": " + path + ".pushes[" + std::to_string(i) + "]");
    } catch (const std::invalid_argument& e) {
      throw common::ConfigError(e.what());
    }
  }
  c.origin = s.file() + ": " + path;
  return c;
}

std::string plant_node_config_keys(const std::string& section) {
  return common::list_fields(section, [&](auto* a) {
    PlantNodeConfig c;
    serialize_section(a, c, section);
  });
}

YAML::Node dump_plant_node_config(const PlantNodeConfig& config, const std::string& section) {
  PlantNodeConfig c = config;
  return common::dump_fields([&](auto* a) {
    a->Section(section.c_str(), "", [&](auto* s) { serialize_section(s, c, section); });
  });
}

}  // namespace mindstep::plant
