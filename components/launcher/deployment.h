#pragma once
// A deployment: which component processes to start, with which configuration, in which order,
// and what ends the run. Loaded strictly from YAML (DDS-free, so it is unit-tested alone).

#include <filesystem>
#include <string>
#include <vector>

#include "common/config_archive.h"

namespace mindstep::launcher {

struct ComponentSpec {
  std::string name;               ///< unique within the deployment, used in logs
  std::string executable;         ///< bare name (looked up next to the launcher, then PATH) or path
  std::filesystem::path config;   ///< passed as --config (relative: to the deployment file)
  std::vector<std::string> args;  ///< extra arguments
  double start_delay_s = 0.0;     ///< wait after the previous component started
  bool required = true;           ///< its failure (non-zero exit) stops the run
  bool ends_run = false;          ///< its clean exit ends the run (e.g. a finite source)

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit(MINDSTEP_NVP(name), "unique name within the deployment, used in logs",
             common::Required{});
    a->Visit(MINDSTEP_NVP(executable), "bare name (next to the launcher, then PATH) or path",
             common::Required{});
    a->Visit(MINDSTEP_NVP(config), "passed as --config", common::InputPath{});
    a->Visit(MINDSTEP_NVP(args), "extra arguments");
    a->Visit(MINDSTEP_NVP(start_delay_s), "wait after the previous component started, s",
             common::Range::at_least(0));
    a->Visit(MINDSTEP_NVP(required), "its failure (non-zero exit) stops the run");
    a->Visit(MINDSTEP_NVP(ends_run), "its clean exit ends the run");
  }
};

struct Deployment {
  std::string name;
  std::filesystem::path file;
  int domain_id = 0;            ///< passed to every component as --domain
  double stop_timeout_s = 5.0;  ///< SIGTERM, then SIGKILL after this long
  double max_duration_s = 0.0;  ///< 0: unlimited; otherwise stop the run after this long
  std::vector<ComponentSpec> components;

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit(MINDSTEP_NVP(name), "deployment name", common::Required{});
    a->Visit(MINDSTEP_NVP(domain_id), "DDS domain passed to every component",
             common::Range::between(0, 232).expect("0..232"));
    a->Visit(MINDSTEP_NVP(stop_timeout_s), "SIGTERM, then SIGKILL after this long, s",
             common::Range::above(0));
    a->Visit(MINDSTEP_NVP(max_duration_s), "stop the run after this long, s; 0: unlimited",
             common::Range::at_least(0));
    a->Visit(MINDSTEP_NVP(components), "component processes, started in order");
  }
};

/// Throws common::ConfigError naming the file and key for any problem (unknown key, duplicate
/// names, no components, negative delays).
Deployment load_deployment(const std::filesystem::path& file);

/// Every key of a deployment file with its default and doc string.
std::string deployment_keys();

}  // namespace mindstep::launcher
