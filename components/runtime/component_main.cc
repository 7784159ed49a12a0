#include "runtime/component_main.h"

#include <spdlog/spdlog.h>

#include <exception>
#include <new>

#include "common/logging.h"
#include "runtime/shutdown.h"

namespace mindstep::runtime {

DdsSettings read_dds_settings(common::ConfigNode& root) {
  DdsSettings s;
  common::ConfigNode dds = root.child("dds");
  dds.get("domain_id", s.domain_id);
  std::string qos;
  dds.get("qos_file", qos);
  if (!qos.empty()) {
    std::filesystem::path p(qos);
    // Relative paths in a file are relative to that file, so deployments can move as a folder.
    if (p.is_relative() && dds.file() != "<string>" && dds.file() != "cli") {
      p = std::filesystem::path(dds.file()).parent_path() / p;
    }
    s.qos_file = p;
  }
  dds.finish();
  return s;
}

int run_component(const ComponentMain& component, int argc, char** argv) {
  CLI::App app(component.description, "mindstep-" + component.name);
  std::string config_file;
  std::vector<std::string> overrides;
  std::string log_level = "info";
  int domain = -1;
  std::string qos_file;
  app.add_option("-c,--config", config_file, "YAML configuration file")->check(CLI::ExistingFile);
  app.add_option("--set", overrides, "override a configuration key: section.key=value (repeatable)");
  app.add_option("--log-level", log_level, "trace, debug, info, warn, error, off");
  app.add_option("--domain", domain, "DDS domain id (overrides dds.domain_id)");
  app.add_option("--qos", qos_file, "QoS profiles XML (overrides dds.qos_file)");
  if (component.add_options) component.add_options(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : 3;
  }

  try {
    common::init_logging(component.name, log_level);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mindstep-%s: %s\n", component.name.c_str(), e.what());
    return 3;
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
    Shutdown::install_signal_handlers();
    const int rc = component.body(ctx);
    spdlog::info("stopped (exit code {})", rc);
    return rc;
  } catch (const common::ConfigError& e) {
    spdlog::error("configuration error: {}", e.what());
    return 2;
  } catch (const std::invalid_argument& e) {
    spdlog::error("configuration error: {}", e.what());
    return 2;
  } catch (const std::bad_alloc&) {
    // The readers bound what inputs may ask for; what still does not fit is this machine's limit.
    spdlog::error("out of memory: an input or configuration value asks for more memory than this "
                  "machine has (std::bad_alloc)");
    return 1;
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
}

}  // namespace mindstep::runtime
