#include "launcher/deployment.h"

#include <set>

#include "common/config.h"

namespace mindstep::launcher {

Deployment load_deployment(const std::filesystem::path& file) {
  using common::ConfigError;
  auto root = common::ConfigNode::load_file(file);
  Deployment d;
  common::ConfigNode dep = root.child("deployment");
  common::load_fields(dep, [&](auto* a) { d.Serialize(a); });
  d.file = file;
  std::set<std::string> names;
  for (std::size_t i = 0; i < d.components.size(); ++i) {
    const ComponentSpec& s = d.components[i];
    const std::string entry = "components[" + std::to_string(i) + "]";
    if (!s.config.empty() && !std::filesystem::exists(s.config)) {
      throw ConfigError(dep.where(entry + ".config") + s.config.string() + " does not exist");
    }
    if (!names.insert(s.name).second) {
      throw ConfigError(dep.where(entry + ".name") + "duplicate component name '" + s.name + "'");
    }
  }
  if (d.components.empty())
    throw ConfigError(dep.where("components") + "expected at least one component");
  root.finish();
  return d;
}

std::string deployment_keys() {
  return common::list_fields("deployment", [](auto* a) {
    Deployment d;
    d.Serialize(a);
  });
}

}  // namespace mindstep::launcher
