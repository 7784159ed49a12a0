#pragma once
// The decoder's signal chain from a raw EEG stream to the 128-Hz signal x_t of eq. 6: channel
// picking by label, 7-30 Hz band-pass at the input rate, resampling to 128 Hz, Laplacian + common
// average. Training and online decoding both go through this class, so they see the same x_t.

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "decoder/bandpass_filter.h"
#include "decoder/resampler.h"
#include "decoder/spatial_filter.h"
#include "decoder/stop_check.h"
#include "eeg/recording.h"

namespace mindstep::decoder {

struct PreprocessingConfig {
  BandpassConfig band;
  double output_rate_hz = 128.0;  ///< classification rate of the paper
  ResamplerConfig resampler;
  SpatialFilterConfig spatial;
};

/// Throws std::invalid_argument naming the field if a setting is out of range.
void validate(const PreprocessingConfig& config);

class Preprocessor {
 public:
  /// channels: canonical labels the decoder uses, in model order; stream_labels: the stream's raw
  /// labels (any order or spelling). Throws std::invalid_argument listing channels the stream
  /// lacks, and for invalid settings or rates (stream rate within eeg::kMinSampleRateHz ..
  /// kMaxSampleRateHz, the band below the input Nyquist rate, at most eeg::kMaxChannels stream
  /// channels), before any filter is designed.
  Preprocessor(const PreprocessingConfig& config, const std::vector<std::string>& channels,
               const std::vector<std::string>& stream_labels, double stream_rate_hz);

  /// Pushes row `row` of a stream chunk (n_samples x n_stream_channels(), physical units) and
  /// writes the 128-Hz outputs it completes (rows of n_channels() values) into out, which has room
  /// for max_outputs_per_input() rows. Returns how many. Input rate; no allocation.
  int push(const Eigen::Ref<const Eigen::MatrixXd>& chunk, Eigen::Index row, double* out);

  /// See Resampler::skip: advances the clock over rejected input, returning the output count.
  std::int64_t skip(std::int64_t n_input_samples) { return resampler_.skip(n_input_samples); }

  void reset();

  std::size_t n_channels() const { return channel_columns_.size(); }
  std::size_t n_stream_channels() const { return n_stream_channels_; }
  int max_outputs_per_input() const { return resampler_.max_outputs_per_input(); }
  double input_rate_hz() const { return input_rate_hz_; }
  double output_rate_hz() const { return output_rate_hz_; }
  /// Group delay of the resampler's linear-phase FIR, s (the band-pass adds a frequency-dependent
  /// delay on top: about 40 ms at 15 Hz for the default band).
  double resampler_delay_s() const { return resampler_.delay_s(); }
  const std::vector<std::size_t>& channel_columns() const { return channel_columns_; }
  const SpatialFilter& spatial_filter() const { return spatial_; }

 private:
  std::size_t n_stream_channels_;
  double input_rate_hz_;
  double output_rate_hz_;
  std::vector<std::size_t> channel_columns_;
  BandpassFilter bandpass_;
  Resampler resampler_;
  SpatialFilter spatial_;
  std::vector<double> picked_;     // one input sample of the model channels
  std::vector<double> resampled_;  // resampler outputs before the spatial filter
};

/// A whole recording through the chain: x (steps x channels) at the output rate and, per step,
/// the source time (s from the recording's first sample) of the newest input sample it contains.
struct PreprocessedSignal {
  Eigen::MatrixXd x;
  std::vector<double> time_s;
  double rate_hz = 0.0;
};
/// Polls `stop` every 4096 input samples (throws StopRequested).
PreprocessedSignal preprocess_recording(const PreprocessingConfig& config,
                                        const std::vector<std::string>& channels,
                                        const eeg::Recording& recording,
                                        const StopCheck& stop = {});

}  // namespace mindstep::decoder
