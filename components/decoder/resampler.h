#pragma once
// Streaming rational resampling (paper §4: 2048 -> 128 Hz; also 160, 200, 256, 500 Hz inputs):
// polyphase FIR, up by L and down by M with L/M the reduced ratio out/in, anti-alias low-pass a
// Kaiser-windowed sinc designed for the ratio.

#include <cstddef>
#include <cstdint>
#include <vector>

namespace mindstep::decoder {

struct ResamplerConfig {
  /// Passband edge as a fraction of the lower of the two Nyquist frequencies (the stopband starts
  /// at that Nyquist frequency, so nothing above it folds back). 0.75 at 128 Hz out: 48 Hz.
  double passband_fraction = 0.75;
  /// Stopband attenuation (and passband ripple 10^(-A/20)), dB; sets the Kaiser beta and length.
  double attenuation_db = 60.0;
};

/// Reduced ratio out/in = up/down of two rates given in Hz (integers up to 1e-9 relative, e.g.
/// 2048 -> 128 gives 1/16, 160 -> 128 gives 4/5). Throws std::invalid_argument if a rate is not
/// positive or not an integer number of Hz (fractional rates would need an approximate ratio).
struct RationalRatio {
  std::int64_t up = 1;
  std::int64_t down = 1;
};
RationalRatio reduced_ratio(double in_rate_hz, double out_rate_hz);

/// Multichannel streaming resampler. Output sample m sits at time m / out_rate on the input's
/// clock (sample 0 of the input at time 0) and, being a linear-phase FIR, shows the input delayed
/// by delay_s(). Output m is produced when input sample floor(m * down / up) arrives.
class Resampler {
 public:
  /// Most taps of the anti-alias prototype (32 MiB of coefficients): the length grows with the
  /// up-sampling factor and as 1 / (1 - passband_fraction), and unbounded it reached 1e8 taps.
  static constexpr std::size_t kMaxTaps = std::size_t{1} << 22;

  /// Throws std::invalid_argument for rates outside eeg::kMinSampleRateHz .. kMaxSampleRateHz or
  /// not an integer number of Hz, n_channels outside 1 .. eeg::kMaxChannels, passband_fraction
  /// outside (0, 1), attenuation_db outside [20, 200], or a filter longer than kMaxTaps.
  Resampler(const ResamplerConfig& config, double in_rate_hz, double out_rate_hz,
            std::size_t n_channels);

  /// Pushes one input sample (n_channels values) and writes the outputs it completes, one row of
  /// n_channels values each, to out (room for max_outputs_per_input() rows). Returns how many.
  /// Called at the input rate; no allocation.
  int push(const double* x, double* out);

  /// Advances the clock by n input samples without feeding data (a rejected chunk): the history
  /// is kept as it was, and the returned count is the number of outputs those samples would have
  /// produced, so the output grid stays exact. No allocation.
  std::int64_t skip(std::int64_t n);

  /// Zeroes history and clock.
  void reset();

  int max_outputs_per_input() const { return max_out_per_in_; }
  /// Group delay of the anti-alias filter, s.
  double delay_s() const { return delay_s_; }
  std::size_t n_taps() const { return taps_.size(); }
  std::size_t n_channels() const { return n_channels_; }
  RationalRatio ratio() const { return ratio_; }
  const std::vector<double>& taps() const { return taps_; }  ///< prototype at rate up * in_rate

 private:
  RationalRatio ratio_;
  std::size_t n_channels_;
  std::size_t taps_per_phase_;
  int max_out_per_in_;
  double delay_s_;
  std::vector<double> taps_;
  std::vector<double> phases_;   // [phase][i]: up * h[phase + (T-1-i) up], oldest history row first
  std::vector<double> history_;  // 2T rows of n_channels (each sample written twice: no wrap)
  std::size_t head_ = 0;         // row of the next input in [0, T)
  std::int64_t r_ = 0;           // next_output * down - current_input * up
};

}  // namespace mindstep::decoder
