#pragma once
// The EEG topics of one stream, written the same way by every source node: the stream info
// (once, transient-local), chunks of samples and markers for cues and annotations. A chunk's
// and a marker's source time is the stream's start time plus their stream time.

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <string>

#include "mindstep/msg/EegChunkPubSubTypes.h"
#include "mindstep/msg/EegStreamInfoPubSubTypes.h"
#include "mindstep/msg/MarkerPubSubTypes.h"
#include "runtime/health.h"
#include "runtime/participant.h"
#include "runtime/writer.h"
#include "source/eeg_backend.h"

namespace mindstep::source {

/// The most samples a chunk of `chunk_duration_s` can hold at `fs`; throws std::invalid_argument
/// naming the key when the stream does not fit the message bounds.
std::size_t checked_max_chunk(double chunk_duration_s, double fs, std::size_t channels);

class EegPublisher {
 public:
  EegPublisher(runtime::Participant& participant, std::string stream_id, std::size_t channels,
               std::size_t max_chunk);

  /// Announces the stream; start_ns is the source time of sample 0.
  void publish_info(const StreamDescription& d, std::int64_t start_ns, std::size_t nominal_chunk);
  /// Publishes rows [0, count) of `block` as chunk `k` starting at stream sample `first_sample`.
  /// False when the writer refused it.
  bool publish_chunk(const Eigen::MatrixXd& block, std::size_t count, std::uint64_t k,
                     std::uint64_t first_sample);
  void publish_marker(const SourceEvent& e);

  double sample_rate_hz() const { return fs_; }
  std::int64_t start_ns() const { return start_ns_; }
  std::uint64_t chunks_written() const { return chunk_writer_.written(); }
  int readers() const { return chunk_writer_.matched(); }
  /// Streaming as fast as the readers take it: reliable history is bounded, so after every 16th
  /// chunk (`k`, counted from 0) wait for the acknowledgments instead of overwriting samples a
  /// reader has not received — in 0.1-s slices, so a stop request is seen promptly even when no
  /// reader acknowledges, and for 5 s at most.
  void pace_fast(std::uint64_t k);
  void wait_for_acknowledgments(double seconds);
  /// Blocks until `readers` chunk readers matched (or a stop request); throws
  /// std::runtime_error naming source.wait_timeout_s after `timeout_s`.
  void wait_for_readers(int readers, double timeout_s);

 private:
  const std::string stream_id_;
  const std::size_t channels_;
  double fs_ = 0.0;
  std::int64_t start_ns_ = 0;
  runtime::Writer<msg::EegStreamInfoPubSubType> info_writer_;
  runtime::Writer<msg::EegChunkPubSubType> chunk_writer_;
  runtime::Writer<msg::MarkerPubSubType> marker_writer_;
  msg::EegChunk chunk_;
  msg::Marker marker_;
  std::uint64_t marker_seq_ = 0;
};

}  // namespace mindstep::source
