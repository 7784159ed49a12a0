#pragma once
// The one skeleton every component process uses: parse the command line (--config, --set,
// --log-level, --domain, --qos, --print-config), load the configuration strictly, install the
// signal handlers, call the component's body, and map failures to the exit codes of
// common/exit_code.h (0 ok, 1 runtime failure, 2 bad input, 3 bad command line).
// CLI11 is only declared here: it is the slowest header of the project to parse, and only the
// components with options or subcommands of their own (add_options) need its definitions.

#include <functional>
#include <string>
#include <vector>

#include "common/config.h"
#include "runtime/health.h"
#include "runtime/participant.h"

namespace CLI {
class App;
}

namespace mindstep::runtime {

/// What the body of a component gets.
struct ComponentContext {
  std::string name;
  common::ConfigNode& config;  ///< the root; the body reads its section and calls finish()
  DdsSettings dds;             ///< from the "dds" section and --domain/--qos
  Health& health;
};

struct ComponentMain {
  std::string name;         ///< e.g. "decoder"
  std::string description;  ///< one line for --help
  /// Adds component-specific options or subcommands to the CLI (optional).
  std::function<void(CLI::App&)> add_options;
  /// Configures and runs until Shutdown::requested(); returns the exit code.
  std::function<int(ComponentContext&)> body;
  /// Every key of the component's section with its default and doc string, listed by --help
  /// (optional; common::list_fields over the section's Serialize).
  std::function<std::string()> config_keys = nullptr;
  /// Reads the component's section and returns it as YAML, `{<section>: {...}}` (optional): the
  /// effective configuration, logged at debug level before the body runs and printed by
  /// --print-config (which then exits 0 without running the body).
  std::function<YAML::Node(common::ConfigNode&)> effective_config = nullptr;
};

int run_component(const ComponentMain& component, int argc, char** argv);

/// Reads the "dds" section (domain_id, qos_file) of a configuration.
DdsSettings read_dds_settings(common::ConfigNode& root);

/// Every key of the "dds" section with its default and doc string.
std::string dds_settings_keys();

/// The "dds" section's fields as YAML.
YAML::Node dump_dds_settings(const DdsSettings& settings);

/// The effective configuration of a run as one line of flow-style YAML, for run summaries of
/// "key: value" lines: `config: {controller: {...}, dds: {...}}`.
std::string config_summary_line(const YAML::Node& effective);

}  // namespace mindstep::runtime
