#pragma once
// Synthetic motor-imagery EEG: a simple physiological generative model whose sensorimotor rhythms
// desynchronize (ERD) over the hemisphere contralateral to the imagined arm.
//
// Model (all amplitudes are RMS at the generator's centre electrode, microvolts):
//  * background: `background_sources` cortical patches spread over the scalp, each a 1/f (pink)
//    noise process, mixed to the electrodes by a spatial kernel exp(-angle^2 / spread^2) (a simple
//    volume-conduction head model), scaled so that every electrode sees `background_uV` RMS;
//  * posterior alpha: two narrow-band generators at O1 and O2 (`alpha_hz`);
//  * sensorimotor mu (`mu_hz`) and beta (`beta_hz`) generators under C3 (left hemisphere) and C4
//    (right hemisphere), narrow-band noise with slowly varying amplitude; their amplitude follows a
//    first-order law (time constant `erd_time_constant_s`) towards 1 - erd_depth over the
//    hemisphere contralateral to the imagined arm (Left intent -> C4 side, Right -> C3 side) and
//    1 + ers_fraction ipsilaterally;
//  * independent sensor noise per electrode;
//  * optional artifacts: frontal eye blinks, temporal EMG bursts (20-100 Hz), power-line noise,
//    one flat (disconnected) channel, one popping electrode (random DC jumps that decay).
// Deterministic: the same configuration and seed give the same samples whatever the chunk sizes;
// artifacts are added on top of (and do not change) the artifact-free signal of the same seed.

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "eeg/intent.h"
#include "eeg/montage.h"
#include "eeg/random.h"

namespace mindstep::eeg {

struct SyntheticEegConfig {
  double sample_rate_hz = 2048.0;
  std::vector<std::string> labels = physionet64_labels();  ///< 10-10 labels, output column order
  std::uint64_t seed = 1;

  // Background activity.
  int background_sources = 32;         ///< number of pink-noise cortical patches
  double background_uV = 10.0;         ///< RMS per electrode
  double background_spread_rad = 0.5;  ///< spatial kernel width of a patch (great-circle angle)

  // Rhythms (RMS at the generator's centre electrode) and their spectral width.
  double alpha_hz = 10.0;
  double alpha_uV = 8.0;
  double mu_hz = 10.5;
  double mu_uV = 6.0;
  double beta_hz = 21.0;
  double beta_uV = 2.5;
  double rhythm_bandwidth_hz = 1.5;  ///< -3 dB width of each narrow-band generator
  double rhythm_spread_rad = 0.3;    ///< spatial kernel width of the alpha/mu/beta generators

  // Motor imagery.
  double erd_depth = 0.5;     ///< fraction of contralateral mu/beta amplitude removed, 0..1
  double ers_fraction = 0.1;  ///< ipsilateral amplitude increase (event-related synchronization)
  double erd_time_constant_s = 0.5;  ///< first-order onset/offset of ERD/ERS

  double sensor_noise_uV = 1.0;  ///< independent white noise per electrode, RMS

  // Artifacts (all off by default).
  double blink_rate_per_min = 0.0;
  double blink_uV = 100.0;  ///< peak at Fpz
  double blink_duration_s = 0.4;
  double emg_burst_rate_per_min = 0.0;  ///< over both temporal sides together
  double emg_uV = 20.0;                 ///< RMS at T7/T8 during a burst
  double emg_burst_duration_s = 0.8;
  double line_noise_uV = 0.0;  ///< sinusoid amplitude (peak), on every electrode
  double line_hz = 50.0;
  std::string flat_channel;     ///< label of a channel that outputs 0 (disconnected), or ""
  std::string popping_channel;  ///< label of an electrode with random DC jumps, or ""
  double popping_rate_per_min = 6.0;
  double popping_uV = 150.0;     ///< size of a jump
  double popping_decay_s = 1.0;  ///< time constant of the jump's decay

  /// Most background sources (each costs a mixing column per sample).
  static constexpr int kMaxBackgroundSources = 4096;

  /// Throws std::invalid_argument naming the field, its value and what was expected; the sample
  /// rate must lie in eeg::kMinSampleRateHz .. kMaxSampleRateHz, labels at most eeg::kMaxChannels.
  void validate() const;
};

class SyntheticEeg {
 public:
  /// Validates the configuration and precomputes the head model; throws std::invalid_argument.
  explicit SyntheticEeg(const SyntheticEegConfig& config);

  /// The intent expressed from the next generated sample on (ERD/ERS then develop with the
  /// configured time constant).
  void set_intent(Intent intent) { intent_ = intent; }
  Intent intent() const { return intent_; }
  /// Scales erd_depth and ers_fraction from the next sample on (fatigue: a tired user's imagery
  /// desynchronizes the rhythm less); clamped to [0, 1/erd_depth] so the depth stays in [0, 1].
  void set_erd_scale(double scale);
  double erd_scale() const { return erd_scale_; }

  /// Fills `out` (n_samples x n_channels, microvolts, columns in config label order) with the next
  /// n_samples samples. Hot path: called at 128 Hz with 16-sample chunks; allocation-free.
  /// Throws std::invalid_argument if out.cols() != n_channels() (the only check).
  void generate(Eigen::Ref<Eigen::MatrixXd> out);

  std::size_t n_channels() const { return montage_.size(); }
  double sample_rate_hz() const { return config_.sample_rate_hz; }
  const Montage& montage() const { return montage_; }
  const SyntheticEegConfig& config() const { return config_; }
  /// Samples generated so far; the next sample's time is samples_generated() / sample_rate_hz().
  std::uint64_t samples_generated() const { return sample_index_; }
  /// Current amplitude factor of the left (C3) and right (C4) sensorimotor rhythms, 1 at rest.
  double left_rhythm_gain() const { return gain_left_; }
  double right_rhythm_gain() const { return gain_right_; }

 private:
  // A first-order IIR section y = x - zero*x1 + pole*y1 of the pinking cascade.
  struct PinkSection {
    double pole, zero;
  };
  // A narrow-band generator: a complex resonator driven by white noise.
  struct Resonator {
    double re = 0, im = 0;
    double c = 1, s = 0;  // r*cos(w), r*sin(w)
    double drive = 0;     // noise gain giving unit RMS of the real part
    double step(Random& rng) {
      const double nr = c * re - s * im + drive * rng.gaussian();
      const double ni = s * re + c * im + drive * rng.gaussian();
      re = nr;
      im = ni;
      return re;
    }
  };
  // Direct-form-I biquad.
  struct Biquad {
    double b0 = 1, b1 = 0, b2 = 0, a1 = 0, a2 = 0;
    double x1 = 0, x2 = 0, y1 = 0, y2 = 0;
    double step(double x) {
      const double y = b0 * x + b1 * x1 + b2 * x2 - a1 * y1 - a2 * y2;
      x2 = x1;
      x1 = x;
      y2 = y1;
      y1 = y;
      return y;
    }
  };
  struct EmgSide {
    Biquad highpass, lowpass;
    std::int64_t remaining = 0;  // samples left in the current burst
    std::int64_t length = 0;
  };

  static const SyntheticEegConfig& validated(const SyntheticEegConfig& config);
  Eigen::VectorXd kernel_column(const Eigen::Vector3d& centre, double spread_rad) const;
  // Set-up, in this order (the rhythms draw their start from rng_ before the warm-up).
  void set_up_pinking();      // the background's pinking cascade and its gain
  void set_up_mixing();       // the head model: sources and rhythm generators to electrodes
  void set_up_rhythms();      // the alpha, mu and beta resonators and the ERD/ERS time constant
  void set_up_artifacts();    // blink, EMG, line noise, flat and popping channels
  void warm_up_background();  // runs the pinking filters into their stationary state

  SyntheticEegConfig config_;
  Montage montage_;
  // Brain activity and sensor noise draw from rng_; every artifact has its own stream, so switching
  // an artifact on leaves the rest of the signal sample-for-sample unchanged.
  Random rng_, blink_rng_, emg_rng_, pop_rng_;
  Intent intent_ = Intent::Rest;
  double erd_scale_ = 1.0;
  std::uint64_t sample_index_ = 0;

  // Background sources.
  std::vector<PinkSection> pink_sections_;
  double pink_gain_ = 1.0;
  Eigen::MatrixXd pink_state_;  // 2 x (sections * sources): previous input and output per section

  // Rhythm generators: alpha L/R, mu L/R, beta L/R.
  Resonator alpha_[2], mu_[2], beta_[2];
  double gain_left_ = 1.0, gain_right_ = 1.0;
  double gain_step_ = 0.0;  // 1 - exp(-dt / tau)

  // Mixing: electrodes x (background sources + 6 rhythm generators), amplitudes folded in.
  Eigen::MatrixXd mixing_;
  Eigen::VectorXd sources_;  // workspace
  Eigen::VectorXd sample_;   // workspace, one multichannel sample

  // Artifacts.
  Eigen::VectorXd blink_weights_, emg_weights_[2], line_weights_;
  std::int64_t blink_remaining_ = 0, blink_length_ = 0;
  EmgSide emg_[2];
  double line_phase_step_ = 0.0;
  int flat_index_ = -1, popping_index_ = -1;
  double popping_offset_ = 0.0, popping_decay_ = 1.0;
};

}  // namespace mindstep::eeg
