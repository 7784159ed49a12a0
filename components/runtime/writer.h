#pragma once
// A typed DataWriter created from a QoS profile, with the counters a heartbeat reports.

#include <atomic>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <stdexcept>
#include <string>

#include "runtime/participant.h"
#include "runtime/topics.h"

namespace mindstep::runtime {

template <typename PubSubT>
class Writer : private eprosima::fastdds::dds::DataWriterListener {
 public:
  using Sample = typename PubSubT::type;

  /// Creates the writer on `spec.name` from `spec.writer_profile`; throws naming the profile.
  Writer(Participant& participant, const TopicSpec& spec) {
    namespace dds = eprosima::fastdds::dds;
    auto* topic = participant.topic<PubSubT>(std::string(spec.name));
    dds::DataWriterQos qos;
    if (participant.publisher()->get_datawriter_qos_from_profile(std::string(spec.writer_profile),
                                                                 qos) != ReturnCode_t::RETCODE_OK) {
      throw std::runtime_error("QoS profile '" + std::string(spec.writer_profile) +
                               "' not found in the loaded QoS file");
    }
    publisher_ = participant.publisher();
    writer_ = publisher_->create_datawriter(topic, qos, this, dds::StatusMask::all());
    if (writer_ == nullptr) {
      throw std::runtime_error("cannot create writer on " + std::string(spec.name) +
                               " with profile " + std::string(spec.writer_profile));
    }
  }
  ~Writer() override {
    if (writer_ != nullptr) {
      writer_->set_listener(nullptr);
      publisher_->delete_datawriter(writer_);
    }
  }
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;

  /// Writes one sample; false when Fast DDS refuses it (e.g. history full on a reliable topic).
  bool write(Sample& sample) {
    const bool ok = writer_->write(&sample);
    (ok ? written_ : failed_).fetch_add(1, std::memory_order_relaxed);
    return ok;
  }

  /// Number of matched readers.
  int matched() const { return matched_.load(); }
  std::uint64_t written() const { return written_.load(); }
  std::uint64_t failed() const { return failed_.load(); }
  std::uint64_t deadline_misses() const { return deadline_misses_.load(); }
  /// Blocks until every reliable reader acknowledged what was written, or the timeout passes.
  bool wait_for_acknowledgments(double timeout_s) {
    return writer_->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(timeout_s)) ==
           ReturnCode_t::RETCODE_OK;
  }
  eprosima::fastdds::dds::DataWriter* get() const { return writer_; }

 private:
  void on_publication_matched(eprosima::fastdds::dds::DataWriter*,
                              const eprosima::fastdds::dds::PublicationMatchedStatus& s) override {
    matched_.store(s.current_count);
  }
  void on_offered_deadline_missed(
      eprosima::fastdds::dds::DataWriter*,
      const eprosima::fastdds::dds::OfferedDeadlineMissedStatus&) override {
    deadline_misses_.fetch_add(1);
  }

  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::DataWriter* writer_ = nullptr;
  std::atomic<int> matched_{0};
  std::atomic<std::uint64_t> written_{0}, failed_{0}, deadline_misses_{0};
};

}  // namespace mindstep::runtime
