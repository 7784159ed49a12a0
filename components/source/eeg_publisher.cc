#include "source/eeg_publisher.h"

#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>
#include <stdexcept>
#include <thread>
#include <utility>

#include "common/clock.h"
#include "runtime/shutdown.h"
#include "runtime/topics.h"

namespace mindstep::source {

std::size_t checked_max_chunk(double chunk_duration_s, double fs, std::size_t channels) {
  if (channels > msg::MAX_EEG_CHANNELS) {
    throw std::invalid_argument(std::to_string(channels) + " channels: more than the " +
                                std::to_string(msg::MAX_EEG_CHANNELS) + " an EEG stream may carry");
  }
  const auto max_chunk = static_cast<std::size_t>(std::ceil(chunk_duration_s * fs)) + 1;
  if (max_chunk * channels > msg::MAX_EEG_CHUNK) {
    throw std::invalid_argument("source.chunk_duration_s: " + std::to_string(chunk_duration_s) +
                                " s x " + std::to_string(channels) +
                                " channels exceeds the chunk bound of " +
                                std::to_string(msg::MAX_EEG_CHUNK) + " values");
  }
  return max_chunk;
}

EegPublisher::EegPublisher(runtime::Participant& participant, std::string stream_id,
                           std::size_t channels, std::size_t max_chunk)
    : stream_id_(std::move(stream_id)),
      channels_(channels),
      info_writer_(participant, runtime::topics::kEegInfo),
      chunk_writer_(participant, runtime::topics::kEegChunk),
      marker_writer_(participant, runtime::topics::kMarker) {
  chunk_.stream_id(stream_id_);
  chunk_.channel_count(static_cast<std::uint32_t>(channels_));
  chunk_.samples().reserve(max_chunk * channels_);
  marker_.stream_id(stream_id_);
}

void EegPublisher::publish_info(const StreamDescription& d, std::int64_t start_ns,
                                std::size_t nominal_chunk) {
  fs_ = d.sample_rate_hz;
  start_ns_ = start_ns;
  msg::EegStreamInfo info;
  info.stream_id(stream_id_);
  info.source_kind(d.kind);
  info.description(d.description.substr(0, 255));
  info.sample_rate_hz(d.sample_rate_hz);
  info.chunk_samples(static_cast<std::uint32_t>(nominal_chunk));
  info.start_time_ns(start_ns);
  for (std::size_t i = 0; i < d.labels.size(); ++i) {
    msg::EegChannel c;
    c.label(d.labels[i].substr(0, 63));
    c.unit(i < d.units.size() ? d.units[i].substr(0, 15) : "uV");
    const auto& p = d.positions[i];
    c.x(p ? p->x() : std::nan(""));
    c.y(p ? p->y() : std::nan(""));
    c.z(p ? p->z() : std::nan(""));
    info.channels().push_back(c);
  }
  info_writer_.write(info);
}

bool EegPublisher::publish_chunk(const Eigen::MatrixXd& block, std::size_t count, std::uint64_t k,
                                 std::uint64_t first_sample) {
  auto& s = chunk_.samples();
  s.resize(count * channels_);
  for (std::size_t r = 0; r < count; ++r) {
    for (std::size_t c = 0; c < channels_; ++c)
      s[r * channels_ + c] =
          static_cast<float>(block(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)));
  }
  const double t_first = static_cast<double>(first_sample) / fs_;
  chunk_.sequence_number(k);
  chunk_.first_sample_index(first_sample);
  chunk_.sample_count(static_cast<std::uint32_t>(count));
  chunk_.source_time_ns(start_ns_ + static_cast<std::int64_t>(std::llround(t_first * 1e9)));
  chunk_.publish_time_ns(common::wall_time_ns());
  return chunk_writer_.write(chunk_);
}

void EegPublisher::publish_marker(const SourceEvent& e) {
  marker_.sequence_number(marker_seq_++);
  marker_.source_time_ns(start_ns_ + static_cast<std::int64_t>(std::llround(e.onset_s * 1e9)));
  marker_.duration_s(e.duration_s);
  marker_.label(e.label.substr(0, 63));
  marker_.code(e.code);
  marker_.publish_time_ns(common::wall_time_ns());
  marker_writer_.write(marker_);
}

void EegPublisher::wait_for_readers(int readers, double timeout_s) {
  spdlog::info("waiting for {} EEG reader(s)", readers);
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (chunk_writer_.matched() < readers && !runtime::Shutdown::requested()) {
    if (std::chrono::steady_clock::now() > end) {
      throw std::runtime_error("no EEG reader matched within source.wait_timeout_s = " +
                               std::to_string(timeout_s) + " s");
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

void EegPublisher::pace_fast(std::uint64_t k) {
  if (k % 16 != 15) return;
  for (int slice = 0; slice < 50 && !runtime::Shutdown::requested(); ++slice) {
    if (chunk_writer_.wait_for_acknowledgments(0.1)) break;
  }
}

void EegPublisher::wait_for_acknowledgments(double seconds) {
  chunk_writer_.wait_for_acknowledgments(seconds);
  marker_writer_.wait_for_acknowledgments(seconds);
}

}  // namespace mindstep::source
