#pragma once
// A deployment: which component processes to start, with which configuration, in which order,
// and what ends the run. Loaded strictly from YAML (DDS-free, so it is unit-tested alone).

#include <filesystem>
#include <string>
#include <vector>

namespace mindstep::launcher {

struct ComponentSpec {
  std::string name;                   ///< unique within the deployment, used in logs
  std::string executable;             ///< bare name (looked up next to the launcher, then PATH) or path
  std::filesystem::path config;       ///< passed as --config (relative: to the deployment file)
  std::vector<std::string> args;      ///< extra arguments
  double start_delay_s = 0.0;         ///< wait after the previous component started
  bool required = true;               ///< its failure (non-zero exit) stops the run
  bool ends_run = false;              ///< its clean exit ends the run (e.g. a finite source)
};

struct Deployment {
  std::string name;
  std::filesystem::path file;
  int domain_id = 0;                  ///< passed to every component as --domain
  double stop_timeout_s = 5.0;        ///< SIGTERM, then SIGKILL after this long
  double max_duration_s = 0.0;        ///< 0: unlimited; otherwise stop the run after this long
  std::vector<ComponentSpec> components;
};

/// Throws common::ConfigError naming the file and key for any problem (unknown key, duplicate
/// names, no components, negative delays).
Deployment load_deployment(const std::filesystem::path& file);

}  // namespace mindstep::launcher
