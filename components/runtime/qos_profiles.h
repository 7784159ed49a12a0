#pragma once
// Loading of the QoS XML profiles: explicitly, by file, with the return code checked. The implicit
// DEFAULT_FASTDDS_PROFILES.xml lookup is switched off so that a stray file in the working
// directory cannot change a deployment's QoS.

#include <filesystem>
#include <string>

namespace mindstep::runtime {

/// The profiles file to use when the configuration names none: $MINDSTEP_QOS_FILE if set, else
/// deploy/qos/mindstep_qos.xml of the source tree this binary was built from.
std::filesystem::path default_qos_file();

/// Loads a profiles file once per process (later calls with the same file are no-ops). Throws
/// std::runtime_error naming the file when it is missing or Fast DDS rejects it.
void load_qos_profiles(const std::filesystem::path& file);

}  // namespace mindstep::runtime
