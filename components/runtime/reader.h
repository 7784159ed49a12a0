#pragma once
// A typed DataReader created from a QoS profile. Samples are delivered to a callback on the
// DDS listener thread (lowest latency) or taken by polling; liveliness and deadline events are
// forwarded so components can fall back to a safe output when a writer disappears.

#include <atomic>
#include <chrono>
#include <fastdds/dds/core/condition/StatusCondition.hpp>
#include <fastdds/dds/core/condition/WaitSet.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <functional>
#include <stdexcept>
#include <string>

#include "runtime/participant.h"
#include "runtime/topics.h"

namespace mindstep::runtime {

template <typename PubSubT>
class Reader : private eprosima::fastdds::dds::DataReaderListener {
 public:
  using Sample = typename PubSubT::type;

  struct Callbacks {
    /// Called for each valid sample, on the DDS listener thread. Keep it short.
    std::function<void(const Sample&, const eprosima::fastdds::dds::SampleInfo&)> on_sample;
    /// Called when the number of alive writers changes (alive_count = writers alive now).
    std::function<void(int alive_count)> on_liveliness;
    /// Called when the requested deadline passes without a sample.
    std::function<void()> on_deadline_missed;
  };

  /// Creates the reader on `spec.name` from `spec.reader_profile`. With callbacks.on_sample
  /// empty the reader is polled with take()/wait_take().
  Reader(Participant& participant, const TopicSpec& spec, Callbacks callbacks = {})
      : callbacks_(std::move(callbacks)) {
    namespace dds = eprosima::fastdds::dds;
    auto* topic = participant.topic<PubSubT>(std::string(spec.name));
    dds::DataReaderQos qos;
    if (participant.subscriber()->get_datareader_qos_from_profile(
            std::string(spec.reader_profile), qos) != ReturnCode_t::RETCODE_OK) {
      throw std::runtime_error("QoS profile '" + std::string(spec.reader_profile) +
                               "' not found in the loaded QoS file");
    }
    subscriber_ = participant.subscriber();
    dds::StatusMask mask = dds::StatusMask::subscription_matched()
                           << dds::StatusMask::liveliness_changed()
                           << dds::StatusMask::requested_deadline_missed();
    if (callbacks_.on_sample) mask << dds::StatusMask::data_available();
    reader_ = subscriber_->create_datareader(topic, qos, this, mask);
    if (reader_ == nullptr) {
      throw std::runtime_error("cannot create reader on " + std::string(spec.name) +
                               " with profile " + std::string(spec.reader_profile));
    }
  }
  ~Reader() override {
    if (reader_ != nullptr) {
      reader_->set_listener(nullptr);
      subscriber_->delete_datareader(reader_);
    }
  }
  Reader(const Reader&) = delete;
  Reader& operator=(const Reader&) = delete;

  /// Takes the next valid sample if there is one (non-blocking).
  bool take(Sample& sample, eprosima::fastdds::dds::SampleInfo* info_out = nullptr) {
    eprosima::fastdds::dds::SampleInfo info;
    while (reader_->take_next_sample(&sample, &info) == ReturnCode_t::RETCODE_OK) {
      if (info.valid_data) {
        received_.fetch_add(1, std::memory_order_relaxed);
        if (info_out) *info_out = info;
        return true;
      }
    }
    return false;
  }

  /// Waits up to `timeout` for a sample and takes it.
  bool wait_take(Sample& sample, std::chrono::nanoseconds timeout,
                 eprosima::fastdds::dds::SampleInfo* info_out = nullptr) {
    if (take(sample, info_out)) return true;
    const auto secs = std::chrono::duration<double>(timeout).count();
    if (!reader_->wait_for_unread_message(eprosima::fastrtps::Duration_t(secs))) return false;
    return take(sample, info_out);
  }

  int matched() const { return matched_.load(); }
  int alive_writers() const { return alive_.load(); }
  std::uint64_t received() const { return received_.load(); }
  std::uint64_t deadline_misses() const { return deadline_misses_.load(); }
  eprosima::fastdds::dds::DataReader* get() const { return reader_; }

 private:
  void on_data_available(eprosima::fastdds::dds::DataReader* r) override {
    eprosima::fastdds::dds::SampleInfo info;
    while (r->take_next_sample(&scratch_, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      received_.fetch_add(1, std::memory_order_relaxed);
      callbacks_.on_sample(scratch_, info);
    }
  }
  void on_subscription_matched(
      eprosima::fastdds::dds::DataReader*,
      const eprosima::fastdds::dds::SubscriptionMatchedStatus& s) override {
    matched_.store(s.current_count);
  }
  void on_liveliness_changed(eprosima::fastdds::dds::DataReader*,
                             const eprosima::fastdds::dds::LivelinessChangedStatus& s) override {
    alive_.store(s.alive_count);
    if (callbacks_.on_liveliness) callbacks_.on_liveliness(s.alive_count);
  }
  void on_requested_deadline_missed(
      eprosima::fastdds::dds::DataReader*,
      const eprosima::fastdds::dds::RequestedDeadlineMissedStatus&) override {
    deadline_misses_.fetch_add(1);
    if (callbacks_.on_deadline_missed) callbacks_.on_deadline_missed();
  }

  Callbacks callbacks_;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
  Sample scratch_;  // reused by the listener so large samples are not reallocated per message
  std::atomic<int> matched_{0}, alive_{0};
  std::atomic<std::uint64_t> received_{0}, deadline_misses_{0};
};

}  // namespace mindstep::runtime
