#include "decoder/preprocessor.h"

#include <cmath>
#include <stdexcept>

#include "eeg/eeg_limits.h"

namespace mindstep::decoder {

void validate(const PreprocessingConfig& c) {
  eeg::check_sample_rate(c.output_rate_hz, "preprocessing.output_rate_hz");
  if (!(c.band.high_hz < 0.5 * c.output_rate_hz)) {
    throw std::invalid_argument("preprocessing.band.high_hz (" + std::to_string(c.band.high_hz) +
                                ") must lie below the output Nyquist rate " +
                                std::to_string(0.5 * c.output_rate_hz) + " Hz");
  }
  if (c.band.order < 1 || c.band.order > 10) {
    throw std::invalid_argument("preprocessing.band.order must be in 1..10, got " +
                                std::to_string(c.band.order));
  }
  if (!(c.band.low_hz > 0) || !(c.band.high_hz > c.band.low_hz)) {
    throw std::invalid_argument("preprocessing.band: need 0 < low_hz < high_hz, got low_hz=" +
                                std::to_string(c.band.low_hz) +
                                " high_hz=" + std::to_string(c.band.high_hz));
  }
  if (!(c.resampler.passband_fraction > 0 && c.resampler.passband_fraction < 1)) {
    throw std::invalid_argument(
        "preprocessing.resampler.passband_fraction must be in (0, 1), got " +
        std::to_string(c.resampler.passband_fraction));
  }
  if (!(c.resampler.attenuation_db >= 20 && c.resampler.attenuation_db <= 200)) {
    throw std::invalid_argument(
        "preprocessing.resampler.attenuation_db must be in [20, 200], got " +
        std::to_string(c.resampler.attenuation_db));
  }
  if (c.spatial.laplacian && (c.spatial.neighbours == 0 || !(c.spatial.max_angle_rad > 0))) {
    throw std::invalid_argument(
        "preprocessing.spatial: neighbours must be > 0 and max_angle_rad > 0 for the Laplacian");
  }
}

namespace {
// Checks everything before the filters are designed: their size follows the stream rate.
std::vector<std::size_t> checked_columns(const PreprocessingConfig& config,
                                         const std::vector<std::string>& channels,
                                         const std::vector<std::string>& stream_labels,
                                         double stream_rate_hz) {
  validate(config);
  eeg::check_sample_rate(stream_rate_hz, "preprocessor: stream rate");
  eeg::check_channel_count(stream_labels.size(), "preprocessor: stream channels");
  if (channels.empty()) throw std::invalid_argument("preprocessor: no channels requested");
  return match_channels(channels, stream_labels);
}
}  // namespace

Preprocessor::Preprocessor(const PreprocessingConfig& config,
                           const std::vector<std::string>& channels,
                           const std::vector<std::string>& stream_labels, double stream_rate_hz)
    : n_stream_channels_(stream_labels.size()),
      input_rate_hz_(stream_rate_hz),
      output_rate_hz_(config.output_rate_hz),
      channel_columns_(checked_columns(config, channels, stream_labels, stream_rate_hz)),
      bandpass_(config.band, stream_rate_hz, channels.size()),
      resampler_(config.resampler, stream_rate_hz, config.output_rate_hz, channels.size()),
      spatial_(config.spatial, channels),
      picked_(channels.size()),
      resampled_(channels.size() * static_cast<std::size_t>(resampler_.max_outputs_per_input())) {}

int Preprocessor::push(const Eigen::Ref<const Eigen::MatrixXd>& chunk, Eigen::Index row,
                       double* out) {
  const std::size_t n = picked_.size();
  for (std::size_t c = 0; c < n; ++c) {
    picked_[c] = chunk(row, static_cast<Eigen::Index>(channel_columns_[c]));
  }
  bandpass_.process_sample(picked_.data());
  const int k = resampler_.push(picked_.data(), resampled_.data());
  for (int i = 0; i < k; ++i) {
    spatial_.apply(resampled_.data() + static_cast<std::size_t>(i) * n,
                   out + static_cast<std::size_t>(i) * n);
  }
  return k;
}

void Preprocessor::reset() {
  bandpass_.reset();
  resampler_.reset();
}

PreprocessedSignal preprocess_recording(const PreprocessingConfig& config,
                                        const std::vector<std::string>& channels,
                                        const eeg::Recording& recording, const StopCheck& stop) {
  if (static_cast<std::size_t>(recording.samples.cols()) != recording.labels.size()) {
    throw std::invalid_argument(
        "recording '" + recording.source + "': " + std::to_string(recording.samples.cols()) +
        " sample columns but " + std::to_string(recording.labels.size()) + " labels");
  }
  if (!recording.samples.allFinite()) {
    throw std::invalid_argument("recording '" + recording.source + "' holds non-finite samples");
  }
  Preprocessor pre(config, channels, recording.labels, recording.sample_rate_hz);
  const auto n = static_cast<Eigen::Index>(channels.size());
  const double expected = std::ceil(static_cast<double>(recording.samples.rows()) *
                                    config.output_rate_hz / recording.sample_rate_hz) +
                          2;
  PreprocessedSignal sig;
  sig.rate_hz = config.output_rate_hz;
  // Row-major staging: the chain writes whole samples; transposed once at the end.
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor> staged(
      n, static_cast<Eigen::Index>(expected));
  sig.time_s.reserve(static_cast<std::size_t>(expected));
  std::vector<double> out(static_cast<std::size_t>(n * pre.max_outputs_per_input()));
  Eigen::Index steps = 0;
  for (Eigen::Index i = 0; i < recording.samples.rows(); ++i) {
    if (i % 4096 == 0 && stop.requested != nullptr && stop.requested()) {
      StopCheck::throw_stopped("preprocessing recording '" + recording.source + "'");
    }
    const int k = pre.push(recording.samples, i, out.data());
    for (int j = 0; j < k; ++j) {
      if (steps == staged.cols()) staged.conservativeResize(n, staged.cols() * 2);
      staged.col(steps) = Eigen::Map<const Eigen::VectorXd>(out.data() + j * n, n);
      sig.time_s.push_back(static_cast<double>(i) / recording.sample_rate_hz);
      ++steps;
    }
  }
  sig.x = staged.leftCols(steps).transpose();
  return sig;
}

}  // namespace mindstep::decoder
