#pragma once
// The decoder's online pipeline for one EEG stream (paper §4): preprocessing to 128 Hz,
// covariance recursion (eq. 6), logit and probabilities (eq. 1-3), hysteresis (eq. 7).

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "decoder/covariance_recursion.h"
#include "decoder/decoder_model.h"
#include "decoder/filtered_log_variance.h"
#include "decoder/hysteresis.h"
#include "decoder/logistic_output.h"
#include "decoder/preprocessor.h"

namespace mindstep::decoder {

struct OnlineDecoderConfig {
  HysteresisConfig hysteresis;
  std::size_t max_chunk_samples = 4096;  ///< longest chunk process() accepts (sizes the workspace)
};

/// One 128-Hz decoder output.
struct DecoderOutput {
  double source_time_s =
      0.0;              ///< time of the newest input sample the output contains (stream clock)
  double p_plus = 0.5;  ///< P(k_t = +1 | C_t), eq. 1
  double logit = 0.0;   ///< a_t, eq. 3
  int command = 0;      ///< c_t of eq. 7 after the class-to-command mapping
  bool valid = true;    ///< false on the output grid of a rejected chunk (command 0)
};

enum class ChunkStatus {
  kOk,                 ///< processed
  kNonFinite,          ///< NaN/Inf in the chunk: rejected, outputs with valid=false, command 0
  kWrongChannelCount,  ///< columns != stream channels: rejected, nothing emitted
  kTooLong,            ///< more rows than max_chunk_samples: rejected, nothing emitted
};
const char* to_string(ChunkStatus s);

struct ChunkResult {
  ChunkStatus status = ChunkStatus::kOk;
  std::span<const DecoderOutput> outputs;  ///< valid until the next process()/reset()
};

/// Where process() spends its time, as the paper reports it (§6: buffering per input sample,
/// classification per 128-Hz step with and without a command sent). Sums of steady_clock
/// intervals (ns) and counts; read with timing(). Accumulated over the decoder's life, reset()
/// included, so that a decoder restarted after a gap still reports its whole run.
struct DecoderTiming {
  std::uint64_t samples = 0;           ///< input samples through the preprocessing
  std::int64_t buffering_ns = 0;       ///< band-pass, resampling, spatial filter of those samples
  std::uint64_t steps_no_command = 0;  ///< 128-Hz steps with c_t = 0
  std::int64_t classify_no_command_ns = 0;
  std::uint64_t steps_command = 0;  ///< 128-Hz steps with c_t != 0
  std::int64_t classify_command_ns = 0;

  /// Means in microseconds (0 without samples / steps).
  double mean_buffering_us() const;
  double mean_classify_no_command_us() const;
  double mean_classify_command_us() const;
  DecoderTiming& operator+=(const DecoderTiming& other);
};

class OnlineDecoder {
 public:
  /// Throws std::invalid_argument if the stream lacks any of the model's channels (listing them),
  /// if the model is invalid, or for invalid settings. Allocates all workspaces.
  OnlineDecoder(const DecoderModel& model, const std::vector<std::string>& stream_labels,
                double stream_rate_hz, const OnlineDecoderConfig& config = {});

  /// Processes a chunk (n_samples x n_stream_channels, physical units, uV) whose first sample was
  /// taken at source_time_of_first_sample_s (stream clock, s). Outputs follow the 128-Hz grid
  /// exactly over any chunking. A bad chunk is rejected with a status, never an exception; on
  /// kNonFinite the filters keep their state from before the chunk, the clock advances, and the
  /// hysteresis restarts from c = 0. Called at the chunk rate; no allocation.
  ChunkResult process(const Eigen::Ref<const Eigen::MatrixXd>& chunk,
                      double source_time_of_first_sample_s);

  /// Back to the state after construction (counters included).
  void reset();

  std::size_t rejected_chunks() const { return rejected_chunks_; }
  std::uint64_t outputs_emitted() const { return outputs_emitted_; }
  const CovarianceRecursion& covariance() const { return covariance_; }
  const Preprocessor& preprocessor() const { return preprocessor_; }
  std::size_t max_outputs_per_chunk() const { return outputs_.size(); }
  const DecoderTiming& timing() const { return timing_; }
  void reset_timing() { timing_ = DecoderTiming{}; }

 private:
  OnlineDecoderConfig config_;
  Preprocessor preprocessor_;
  CovarianceRecursion covariance_;
  ModelKind kind_;
  IncrementalLogit logit_;   // kCovarianceLogit (rank 0 otherwise)
  FilteredLogVariance csp_;  // kCspLda (no filter otherwise)
  Hysteresis hysteresis_;
  std::vector<double> x_;               // preprocessed outputs of one input sample
  std::vector<DecoderOutput> outputs_;  // fixed capacity
  std::size_t rejected_chunks_ = 0;
  std::uint64_t outputs_emitted_ = 0;
  DecoderTiming timing_;
};

}  // namespace mindstep::decoder
