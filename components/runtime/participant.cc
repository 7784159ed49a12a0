#include "runtime/participant.h"

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <stdexcept>

#include "runtime/qos_profiles.h"
#include "runtime/topics.h"

namespace mindstep::runtime {

namespace dds = eprosima::fastdds::dds;

Participant::Participant(const DdsSettings& settings, const std::string& name) : name_(name) {
  const auto qos_file = settings.qos_file.empty() ? default_qos_file() : settings.qos_file;
  load_qos_profiles(qos_file);
  if (settings.domain_id < 0 || settings.domain_id > 232) {
    throw std::runtime_error("dds.domain_id: " + std::to_string(settings.domain_id) +
                             " is outside the valid DDS domain range 0..232");
  }
  auto* factory = dds::DomainParticipantFactory::get_instance();
  dds::DomainParticipantQos qos;
  if (factory->get_participant_qos_from_profile(std::string(kParticipantProfile), qos) !=
      ReturnCode_t::RETCODE_OK) {
    throw std::runtime_error(qos_file.string() + ": no participant profile '" +
                             std::string(kParticipantProfile) + "'");
  }
  qos.name(name);
  participant_ = factory->create_participant(settings.domain_id, qos);
  if (participant_ == nullptr) {
    throw std::runtime_error("cannot create DDS participant '" + name + "' on domain " +
                             std::to_string(settings.domain_id));
  }
  publisher_ = participant_->create_publisher(dds::PUBLISHER_QOS_DEFAULT);
  subscriber_ = participant_->create_subscriber(dds::SUBSCRIBER_QOS_DEFAULT);
  if (publisher_ == nullptr || subscriber_ == nullptr) {
    participant_->delete_contained_entities();
    factory->delete_participant(participant_);
    throw std::runtime_error("cannot create DDS publisher/subscriber for '" + name + "'");
  }
}

Participant::~Participant() {
  if (participant_ == nullptr) return;
  participant_->delete_contained_entities();
  dds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

dds::Topic* Participant::topic_impl(const std::string& topic_name, dds::TypeSupport type) {
  std::lock_guard lock(mutex_);
  if (auto it = topics_.find(topic_name); it != topics_.end()) return it->second;
  const std::string type_name = type.get_type_name();
  if (participant_->find_type(type_name).empty()) {
    if (type.register_type(participant_) != ReturnCode_t::RETCODE_OK) {
      throw std::runtime_error("cannot register DDS type " + type_name);
    }
  }
  dds::Topic* t = participant_->create_topic(topic_name, type_name, dds::TOPIC_QOS_DEFAULT);
  if (t == nullptr) {
    throw std::runtime_error("cannot create topic " + topic_name + " of type " + type_name);
  }
  topics_[topic_name] = t;
  return t;
}

}  // namespace mindstep::runtime
