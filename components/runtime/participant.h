#pragma once
// RAII ownership of a DomainParticipant with one publisher and one subscriber, and typed topic
// registration. Every component creates exactly one Participant; writers and readers are created
// from QoS profiles by name (runtime/writer.h, runtime/reader.h).

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <string>

namespace mindstep::runtime {

/// DDS settings of a component (configuration section "dds").
struct DdsSettings {
  int domain_id = 0;               ///< DDS domain; deployments on a shared network pick their own
  std::filesystem::path qos_file;  ///< empty: default_qos_file()
};

class Participant {
 public:
  /// Loads the QoS profiles and creates the participant from the "mindstep.participant" profile.
  /// Throws std::runtime_error naming what failed.
  Participant(const DdsSettings& settings, const std::string& name);
  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  /// The topic of the given name for the PubSubType, registering the type on first use.
  template <typename PubSubT>
  eprosima::fastdds::dds::Topic* topic(const std::string& topic_name);

  eprosima::fastdds::dds::DomainParticipant* get() const { return participant_; }
  eprosima::fastdds::dds::Publisher* publisher() const { return publisher_; }
  eprosima::fastdds::dds::Subscriber* subscriber() const { return subscriber_; }
  const std::string& name() const { return name_; }

 private:
  eprosima::fastdds::dds::Topic* topic_impl(const std::string& topic_name,
                                            eprosima::fastdds::dds::TypeSupport type);

  std::string name_;
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  std::mutex mutex_;
  std::map<std::string, eprosima::fastdds::dds::Topic*> topics_;
};

template <typename PubSubT>
eprosima::fastdds::dds::Topic* Participant::topic(const std::string& topic_name) {
  return topic_impl(topic_name, eprosima::fastdds::dds::TypeSupport(new PubSubT()));
}

}  // namespace mindstep::runtime
