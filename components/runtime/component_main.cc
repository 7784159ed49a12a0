#include "runtime/component_main.h"

#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <new>

#include "common/config_archive.h"
#include "common/exit_code.h"
#include "common/logging.h"
#include "runtime/shutdown.h"

namespace mindstep::runtime {

namespace {

// DdsSettings lives in the participant header, which knows nothing of files.
template <class Archive>
void Serialize(Archive* a, DdsSettings& s) {
  a->Visit("domain_id", &s.domain_id, "DDS domain (--domain overrides)",
           common::Range::between(0, 232));
  // Relative paths in a file are relative to that file, so deployments can move as a folder.
  a->Visit("qos_file", &s.qos_file,
           "QoS profiles XML; empty: the installed default (--qos overrides)", common::InputPath{});
}

}  // namespace

DdsSettings read_dds_settings(common::ConfigNode& root) {
  DdsSettings s;
  common::load_fields(root.child("dds"), [&](auto* a) { Serialize(a, s); });
  return s;
}

std::string dds_settings_keys() {
  return common::list_fields("dds", [](auto* a) {
    DdsSettings s;
    Serialize(a, s);
  });
}

YAML::Node dump_dds_settings(const DdsSettings& settings) {
  DdsSettings s = settings;
  return common::dump_fields([&](auto* a) { Serialize(a, s); });
}

std::string config_summary_line(const YAML::Node& effective) {
  YAML::Emitter e;
  e << YAML::Flow << effective;
  return std::string("config: ") + e.c_str();
}

int run_component(const ComponentMain& component, int argc, char** argv) {
  CLI::App app(component.description, "mindstep-" + component.name);
  std::string config_file;
  std::vector<std::string> overrides;
  std::string log_level = "info";
  int domain = -1;
  std::string qos_file;
  app.add_option("-c,--config", config_file, "YAML configuration file")->check(CLI::ExistingFile);
  app.add_option("--set", overrides,
                 "override a configuration key: section.key=value (repeatable)");
  app.add_option("--log-level", log_level, "trace, debug, info, warn, error, off");
  app.add_option("--domain", domain, "DDS domain id (overrides dds.domain_id)")
      ->check(CLI::Range(0, 232));  // the bound of dds.domain_id
  app.add_option("--qos", qos_file, "QoS profiles XML (overrides dds.qos_file)");
  bool print_config = false;
  if (component.effective_config) {
    app.add_flag("--print-config", print_config,
                 "print the effective configuration (file, then --set) as YAML and exit");
  }
  if (component.config_keys) {
    app.footer(
        "Configuration keys (section.key = default; --set section.key= restores the default):\n" +
        component.config_keys() + dds_settings_keys());
  }
  if (component.add_options) component.add_options(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return common::usage_exit_code(app.exit(e));
  }

  try {
    common::init_logging(component.name, log_level);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mindstep-%s: %s\n", component.name.c_str(), e.what());
    return common::kExitUsage;
  }

  Health health;
  try {
    YAML::Node root;
    std::string origin = "<defaults>";
    if (!config_file.empty()) {
      root = common::ConfigNode::load_file(config_file).yaml();
      origin = config_file;
    }
    for (const auto& o : overrides) common::apply_override(root, o);
    common::ConfigNode config(root, origin, "");
    ComponentContext ctx{component.name, config, read_dds_settings(config), health};
    if (domain >= 0) ctx.dds.domain_id = domain;
    if (!qos_file.empty()) ctx.dds.qos_file = qos_file;
    if (component.effective_config) {
      // A fresh view of the same tree: the body's own reading must still see every key unread.
      common::ConfigNode fresh(root, origin, "");
      YAML::Node effective = component.effective_config(fresh);
      effective["dds"] = dump_dds_settings(ctx.dds);
      const std::string text = common::to_yaml_text(effective);
      if (print_config) {
        std::fputs(text.c_str(), stdout);
        return common::kExitOk;
      }
      spdlog::debug("effective configuration:\n{}", text);
    }
    Shutdown::install_signal_handlers();
    const int rc = component.body(ctx);
    spdlog::info("stopped (exit code {})", rc);
    return rc;
  } catch (const common::UsageError& e) {
    spdlog::error("{}", e.what());
    return common::kExitUsage;
  } catch (const common::ConfigError& e) {
    spdlog::error("configuration error: {}", e.what());
    return common::kExitBadInput;
  } catch (const common::InputError& e) {
    spdlog::error("bad input: {}", e.what());
    return common::kExitBadInput;
  } catch (const std::invalid_argument& e) {
    spdlog::error("configuration error: {}", e.what());
    return common::kExitBadInput;
  } catch (const std::bad_alloc&) {
    // The readers bound what inputs may ask for; what still does not fit is this machine's limit.
    spdlog::error(
        "out of memory: an input or configuration value asks for more memory than this "
        "machine has (std::bad_alloc)");
    return common::kExitRuntime;
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return common::kExitRuntime;
  }
}

}  // namespace mindstep::runtime
