#include "runtime/qos_profiles.h"

#include <cstdlib>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <mutex>
#include <set>
#include <stdexcept>

namespace mindstep::runtime {

namespace dds = eprosima::fastdds::dds;

std::filesystem::path default_qos_file() {
  if (const char* env = std::getenv("MINDSTEP_QOS_FILE"); env != nullptr && *env != '\0')
    return env;
  return MINDSTEP_DEFAULT_QOS_FILE;
}

void load_qos_profiles(const std::filesystem::path& file) {
  static std::mutex mutex;
  static std::set<std::string> loaded;
  std::lock_guard lock(mutex);
  const std::string key = std::filesystem::absolute(file).lexically_normal().string();
  if (loaded.count(key)) return;
  if (!std::filesystem::is_regular_file(file)) {
    throw std::runtime_error(file.string() + ": QoS profiles file not found");
  }
  // Must be set before the factory first looks for the default file.
  setenv("SKIP_DEFAULT_XML_FILE", "1", 1);
  auto* factory = dds::DomainParticipantFactory::get_instance();
  if (factory->load_XML_profiles_file(file.string()) != ReturnCode_t::RETCODE_OK) {
    throw std::runtime_error(file.string() +
                             ": Fast DDS rejected the QoS profiles file (see its log above)");
  }
  loaded.insert(key);
}

}  // namespace mindstep::runtime
