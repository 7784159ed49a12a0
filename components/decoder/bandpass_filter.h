#pragma once
// Causal Butterworth band-pass (paper §4: 7-30 Hz before down-sampling), designed at run time for
// the stream's sampling rate and run as cascaded second-order sections with per-channel state.

#include <cstddef>
#include <vector>

namespace mindstep::decoder {

/// Band-pass design parameters. The filter is the bilinear transform (with prewarped band edges)
/// of an analog Butterworth band-pass built from an order-`order` low-pass prototype, so it has
/// 2*order poles, `order` second-order sections, and -3 dB at exactly low_hz and high_hz.
struct BandpassConfig {
  double low_hz = 7.0;    ///< lower -3 dB edge, Hz
  double high_hz = 30.0;  ///< upper -3 dB edge, Hz
  int order = 4;          ///< order of the low-pass prototype, 1..10
};

/// One second-order section y = (b0 + b1 z^-1 + b2 z^-2) / (1 + a1 z^-1 + a2 z^-2) x.
struct Biquad {
  double b0 = 1, b1 = 0, b2 = 0, a1 = 0, a2 = 0;
};

/// The sections of the band-pass for a sampling rate (Hz), unit gain at the geometric centre of
/// the prewarped band. Throws std::invalid_argument if the rate is outside eeg::kMinSampleRateHz ..
/// kMaxSampleRateHz, the band is not 0 < low < high < rate/2 or the order is out of range.
std::vector<Biquad> design_butterworth_bandpass(const BandpassConfig& config,
                                                double sample_rate_hz);

/// |H(f)| of the designed filter predicted by the analytic Butterworth formula through the bilinear
/// frequency map w = tan(pi f / fs): |H|^2 = 1 / (1 + ((w^2 - w0^2) / (B w))^(2 order)), with
/// wl, wh the prewarped edges, w0^2 = wl wh and B = wh - wl.
double butterworth_bandpass_magnitude(const BandpassConfig& config, double sample_rate_hz,
                                      double frequency_hz);

/// |H(f)| of a cascade of sections evaluated on the unit circle (independent of the design).
double cascade_magnitude(const std::vector<Biquad>& sections, double sample_rate_hz,
                         double frequency_hz);

/// Streaming multichannel band-pass (transposed direct form II per section and channel).
class BandpassFilter {
 public:
  /// Throws std::invalid_argument as design_butterworth_bandpass, or if n_channels is outside
  /// 1 .. eeg::kMaxChannels.
  BandpassFilter(const BandpassConfig& config, double sample_rate_hz, std::size_t n_channels);

  /// Filters one multichannel sample in place (x has n_channels() values). Called at the input
  /// rate (e.g. 2048 Hz); no allocation.
  void process_sample(double* x);

  /// Zeroes the state (as at construction).
  void reset();

  std::size_t n_channels() const { return n_channels_; }
  const std::vector<Biquad>& sections() const { return sections_; }

 private:
  std::vector<Biquad> sections_;
  std::size_t n_channels_;
  std::vector<double> state_;  // per section: s1[n_channels], s2[n_channels]
};

}  // namespace mindstep::decoder
