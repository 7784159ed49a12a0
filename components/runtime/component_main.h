#pragma once
// The one skeleton every component process uses: parse the command line (--config, --set,
// --log-level, --domain, --qos), load the configuration strictly, install the signal handlers,
// call the component's body, and map failures to exit codes:
//   0  stopped cleanly      2  configuration error (bad file, key, value; message names it)
//   1  runtime failure      3  bad command line

#include <CLI/CLI.hpp>

#include <functional>
#include <string>
#include <vector>

#include "common/config.h"
#include "runtime/health.h"
#include "runtime/participant.h"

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
};

int run_component(const ComponentMain& component, int argc, char** argv);

/// Reads the "dds" section (domain_id, qos_file) of a configuration.
DdsSettings read_dds_settings(common::ConfigNode& root);

}  // namespace mindstep::runtime
