#include "launcher/deployment.h"

#include <set>

#include "common/config.h"

namespace mindstep::launcher {

Deployment load_deployment(const std::filesystem::path& file) {
  using common::ConfigError;
  auto root = common::ConfigNode::load_file(file);
  Deployment d;
  d.file = file;
  auto dep = root.child("deployment");
  dep.require("name", d.name);
  dep.get("domain_id", d.domain_id);
  dep.get("stop_timeout_s", d.stop_timeout_s);
  dep.get("max_duration_s", d.max_duration_s);
  if (d.domain_id < 0 || d.domain_id > 232) throw ConfigError(dep.where("domain_id") + "expected 0..232");
  if (d.stop_timeout_s <= 0) throw ConfigError(dep.where("stop_timeout_s") + "expected > 0");
  if (d.max_duration_s < 0) throw ConfigError(dep.where("max_duration_s") + "expected >= 0");
  std::set<std::string> names;
  for (auto& c : dep.children("components")) {
    ComponentSpec s;
    c.require("name", s.name);
    c.require("executable", s.executable);
    std::string cfg;
    c.get("config", cfg);
    if (!cfg.empty()) {
      s.config = cfg;
      if (s.config.is_relative()) s.config = file.parent_path() / s.config;
      if (!std::filesystem::exists(s.config)) {
        throw ConfigError(c.where("config") + s.config.string() + " does not exist");
      }
    }
    c.get("args", s.args);
    c.get("start_delay_s", s.start_delay_s);
    c.get("required", s.required);
    c.get("ends_run", s.ends_run);
    c.finish();
    if (s.start_delay_s < 0) throw ConfigError(c.where("start_delay_s") + "expected >= 0");
    if (!names.insert(s.name).second) throw ConfigError(c.where("name") + "duplicate component name '" + s.name + "'");
    d.components.push_back(std::move(s));
  }
  if (d.components.empty()) throw ConfigError(dep.where("components") + "expected at least one component");
  dep.finish();
  root.finish();
  return d;
}

}  // namespace mindstep::launcher
