#pragma once
// The source process's node: a backend's EEG stream on the EEG topics (stream info once,
// transient-local; chunks of source.chunk_duration_s; markers for cues and annotations), as fast
// as the readers take it or paced by the wall clock.

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "runtime/component_main.h"
#include "runtime/heartbeat.h"
#include "runtime/participant.h"
#include "source/eeg_backend.h"
#include "source/eeg_publisher.h"
#include "source/source_config.h"

namespace mindstep::source {

class SourceNode {
 public:
  /// Makes the backend and checks that its chunks fit the EEG messages (std::invalid_argument
  /// otherwise) before creating the DDS writers.
  SourceNode(runtime::ComponentContext& ctx, SourceConfig cfg);

  /// Streams until the source ends or a stop is requested; returns the exit code.
  int run();

 private:
  void start_stream();
  std::uint64_t run_fast();  // returns the index of the next chunk
  void run_realtime(std::uint64_t first_chunk);
  bool publish_chunk(std::uint64_t k);  // false: the source ended
  void publish_markers(double until_s);
  void publish_samples(std::uint64_t k, std::size_t count);
  void finish();

  runtime::ComponentContext& ctx_;
  const SourceConfig cfg_;
  const std::unique_ptr<EegBackend> backend_;
  const double fs_;
  const std::size_t channels_;
  const std::size_t max_chunk_;
  runtime::Participant participant_;
  runtime::HeartbeatPublisher heartbeat_;
  EegPublisher publisher_;

  Eigen::MatrixXd block_;
  std::vector<SourceEvent> events_;
  std::uint64_t sample_index_ = 0;
  bool ended_ = false;
};

}  // namespace mindstep::source
