#include "eeg/synthetic_eeg.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "eeg/eeg_limits.h"
#include "eeg/number_text.h"

namespace mindstep::eeg {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

[[noreturn]] void bad(const std::string& field, const std::string& value,
                      const std::string& expected) {
  throw std::invalid_argument("SyntheticEegConfig." + field + " = " + value + " (expected " +
                              expected + ")");
}

void require_finite_nonnegative(const std::string& field, double v) {
  if (!std::isfinite(v) || v < 0) bad(field, number_text(v), "a finite value >= 0");
}

void require_positive(const std::string& field, double v) {
  if (!std::isfinite(v) || v <= 0) bad(field, number_text(v), "a finite value > 0");
}

void require_below_nyquist(const std::string& field, double hz, double fs) {
  require_positive(field, hz);
  if (hz >= 0.45 * fs)
    bad(field, number_text(hz) + " Hz", "< 0.45 x sample_rate_hz = " + number_text(0.45 * fs));
}

// Second-order Butterworth sections (bilinear transform, RBJ audio-EQ formulas).
template <typename Biquad>
void design_butterworth(Biquad& q, double cutoff_hz, double fs, bool highpass) {
  const double w0 = kTwoPi * cutoff_hz / fs;
  const double alpha = std::sin(w0) / std::numbers::sqrt2;  // Q = 1/sqrt(2)
  const double cw = std::cos(w0);
  const double a0 = 1 + alpha;
  if (highpass) {
    q.b0 = (1 + cw) / 2 / a0;
    q.b1 = -(1 + cw) / a0;
  } else {
    q.b0 = (1 - cw) / 2 / a0;
    q.b1 = (1 - cw) / a0;
  }
  q.b2 = q.b0;
  q.a1 = -2 * cw / a0;
  q.a2 = (1 - alpha) / a0;
}

// Where a generator sits: a 10-10 electrode's position (the labels used here are all known).
Eigen::Vector3d electrode(const char* label) { return *position_10_10(label); }

}  // namespace

void SyntheticEegConfig::validate() const {
  // The generator's set-up loops over ~13 s of samples: at 1e12 Hz that never ended.
  if (!(sample_rate_hz >= kMinSampleRateHz && sample_rate_hz <= kMaxSampleRateHz)) {
    bad("sample_rate_hz", number_text(sample_rate_hz) + " Hz",
        "an EEG sample rate in " + number_text(kMinSampleRateHz) + " .. " +
            number_text(kMaxSampleRateHz) + " Hz");
  }
  if (labels.empty()) bad("labels", "[]", "at least one 10-10 electrode label");
  if (labels.size() > kMaxChannels) {
    bad("labels", std::to_string(labels.size()) + " labels",
        "at most " + std::to_string(kMaxChannels));
  }
  // Each source is a column of the electrode mixing matrix, updated every sample.
  if (background_sources < 1 || background_sources > kMaxBackgroundSources) {
    bad("background_sources", std::to_string(background_sources),
        "1 .. " + std::to_string(kMaxBackgroundSources));
  }
  require_finite_nonnegative("background_uV", background_uV);
  require_positive("background_spread_rad", background_spread_rad);
  require_below_nyquist("alpha_hz", alpha_hz, sample_rate_hz);
  require_below_nyquist("mu_hz", mu_hz, sample_rate_hz);
  require_below_nyquist("beta_hz", beta_hz, sample_rate_hz);
  require_finite_nonnegative("alpha_uV", alpha_uV);
  require_finite_nonnegative("mu_uV", mu_uV);
  require_finite_nonnegative("beta_uV", beta_uV);
  require_positive("rhythm_bandwidth_hz", rhythm_bandwidth_hz);
  if (rhythm_bandwidth_hz > 0.1 * sample_rate_hz) {
    bad("rhythm_bandwidth_hz", number_text(rhythm_bandwidth_hz), "<= 0.1 x sample_rate_hz");
  }
  require_positive("rhythm_spread_rad", rhythm_spread_rad);
  if (!(erd_depth >= 0 && erd_depth <= 1))
    bad("erd_depth", number_text(erd_depth), "a fraction in [0, 1]");
  require_finite_nonnegative("ers_fraction", ers_fraction);
  require_positive("erd_time_constant_s", erd_time_constant_s);
  require_finite_nonnegative("sensor_noise_uV", sensor_noise_uV);
  require_finite_nonnegative("blink_rate_per_min", blink_rate_per_min);
  require_finite_nonnegative("blink_uV", blink_uV);
  require_positive("blink_duration_s", blink_duration_s);
  require_finite_nonnegative("emg_burst_rate_per_min", emg_burst_rate_per_min);
  require_finite_nonnegative("emg_uV", emg_uV);
  require_positive("emg_burst_duration_s", emg_burst_duration_s);
  if (emg_burst_rate_per_min > 0 && sample_rate_hz < 250) {
    bad("sample_rate_hz", number_text(sample_rate_hz),
        ">= 250 Hz when emg_burst_rate_per_min > 0 (EMG spans 20-100 Hz)");
  }
  require_finite_nonnegative("line_noise_uV", line_noise_uV);
  if (line_noise_uV > 0) require_below_nyquist("line_hz", line_hz, sample_rate_hz);
  require_finite_nonnegative("popping_rate_per_min", popping_rate_per_min);
  require_finite_nonnegative("popping_uV", popping_uV);
  require_positive("popping_decay_s", popping_decay_s);
  const Montage montage(labels);  // throws std::invalid_argument naming an unknown label
  for (const auto& [field, label] :
       {std::pair<const char*, const std::string&>{"flat_channel", flat_channel},
        std::pair<const char*, const std::string&>{"popping_channel", popping_channel}}) {
    if (!label.empty() && !montage.index_of(label)) {
      bad(field, "'" + label + "'", "\"\" or one of the configured labels");
    }
  }
}

const SyntheticEegConfig& SyntheticEeg::validated(const SyntheticEegConfig& config) {
  config.validate();
  return config;
}

Eigen::VectorXd SyntheticEeg::kernel_column(const Eigen::Vector3d& centre,
                                            double spread_rad) const {
  Eigen::VectorXd w(montage_.size());
  for (std::size_t e = 0; e < montage_.size(); ++e) {
    const Eigen::Vector3d& p = montage_.position(e);
    const double angle = std::atan2(p.cross(centre).norm(), p.dot(centre));
    w(static_cast<Eigen::Index>(e)) = std::exp(-(angle * angle) / (spread_rad * spread_rad));
  }
  return w;
}

SyntheticEeg::SyntheticEeg(const SyntheticEegConfig& config)
    : config_(validated(config)),
      montage_(config.labels),
      rng_(config.seed),
      blink_rng_(config.seed ^ 0xb1b1b1b1b1b1b1b1ULL),
      emg_rng_(config.seed ^ 0xe3e3e3e3e3e3e3e3ULL),
      pop_rng_(config.seed ^ 0x9090909090909090ULL) {
  set_up_pinking();
  set_up_mixing();
  // The rhythm generators draw their start from rng_ before the background's warm-up does.
  set_up_rhythms();
  set_up_artifacts();
  warm_up_background();
}

void SyntheticEeg::set_up_pinking() {
  const double fs = config_.sample_rate_hz;
  // Pinking cascade: poles an octave apart from 0.5 Hz, zeros half an octave above each pole
  // (one fewer zero than poles), so the power falls as 1/f between the first pole and the last,
  // and as 1/f^2 above it.
  const double top = std::min(128.0, 0.25 * fs);
  for (double f = 0.5; f <= top; f *= 2) {
    const double fz = f * std::numbers::sqrt2;
    const bool last = fz * std::numbers::sqrt2 > top;
    pink_sections_.push_back(
        {std::exp(-kTwoPi * f / fs), last ? 0.0 : std::exp(-kTwoPi * fz / fs)});
  }
  {  // Unit-variance normalization from the cascade's impulse response energy.
    const std::size_t n = static_cast<std::size_t>(40.0 * fs / (kTwoPi * 0.5)) + 1000;
    std::vector<double> x1(pink_sections_.size(), 0.0), y1(pink_sections_.size(), 0.0);
    double energy = 0;
    for (std::size_t i = 0; i < n; ++i) {
      double v = i == 0 ? 1.0 : 0.0;
      for (std::size_t k = 0; k < pink_sections_.size(); ++k) {
        const double y = v - pink_sections_[k].zero * x1[k] + pink_sections_[k].pole * y1[k];
        x1[k] = v;
        y1[k] = y;
        v = y;
      }
      energy += v * v;
    }
    pink_gain_ = 1.0 / std::sqrt(energy);
  }
  pink_state_ = Eigen::MatrixXd::Zero(
      2, static_cast<Eigen::Index>(pink_sections_.size()) * config_.background_sources);
}

void SyntheticEeg::set_up_mixing() {
  const auto n_ch = static_cast<Eigen::Index>(montage_.size());
  const int n_bg = config_.background_sources;
  // Head model: background patches spread quasi-uniformly (Fibonacci spiral) over the scalp down
  // to 20 deg below the equator, each seen through a Gaussian kernel of great-circle angle.
  mixing_.resize(n_ch, n_bg + 6);
  const double golden = std::numbers::pi * (3.0 - std::sqrt(5.0));
  const double z_min = -0.35;
  for (int j = 0; j < n_bg; ++j) {
    const double z = 1.0 - (j + 0.5) / n_bg * (1.0 - z_min);
    const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
    const Eigen::Vector3d c(r * std::cos(golden * j), r * std::sin(golden * j), z);
    mixing_.col(j) = kernel_column(c, config_.background_spread_rad);
  }
  for (Eigen::Index e = 0; e < n_ch; ++e) {
    const double norm = mixing_.row(e).head(n_bg).norm();
    // Every electrode sees the same background RMS whatever the patch layout near it.
    mixing_.row(e).head(n_bg) *= norm > 0 ? config_.background_uV / norm : 0.0;
  }
  const double sr = config_.rhythm_spread_rad;
  mixing_.col(n_bg + 0) = config_.alpha_uV * kernel_column(electrode("O1"), sr);
  mixing_.col(n_bg + 1) = config_.alpha_uV * kernel_column(electrode("O2"), sr);
  mixing_.col(n_bg + 2) = config_.mu_uV * kernel_column(electrode("C3"), sr);
  mixing_.col(n_bg + 3) = config_.mu_uV * kernel_column(electrode("C4"), sr);
  mixing_.col(n_bg + 4) = config_.beta_uV * kernel_column(electrode("C3"), sr);
  mixing_.col(n_bg + 5) = config_.beta_uV * kernel_column(electrode("C4"), sr);
  sources_ = Eigen::VectorXd::Zero(n_bg + 6);
  sample_ = Eigen::VectorXd::Zero(n_ch);
}

void SyntheticEeg::set_up_rhythms() {
  const double fs = config_.sample_rate_hz;
  // Narrow-band generators: complex pole r e^{iw}, r = exp(-pi B / fs) gives a -3 dB width B.
  const double r = std::exp(-std::numbers::pi * config_.rhythm_bandwidth_hz / fs);
  auto init = [&](Resonator& g, double hz) {
    g.c = r * std::cos(kTwoPi * hz / fs);
    g.s = r * std::sin(kTwoPi * hz / fs);
    g.drive = std::sqrt(1.0 - r * r);
    g.re = rng_.gaussian();  // start in the stationary distribution
    g.im = rng_.gaussian();
  };
  for (int h = 0; h < 2; ++h) {
    init(alpha_[h], config_.alpha_hz);
    init(mu_[h], config_.mu_hz);
    init(beta_[h], config_.beta_hz);
  }
  gain_step_ = 1.0 - std::exp(-1.0 / (fs * config_.erd_time_constant_s));
}

void SyntheticEeg::set_up_artifacts() {
  const double fs = config_.sample_rate_hz;
  const auto n_ch = static_cast<Eigen::Index>(montage_.size());
  blink_weights_ = config_.blink_uV * kernel_column(electrode("Fpz"), 0.6);
  emg_weights_[0] = config_.emg_uV * kernel_column(electrode("T7"), 0.35);
  emg_weights_[1] = config_.emg_uV * kernel_column(electrode("T8"), 0.35);
  for (EmgSide& side : emg_) {
    design_butterworth(side.highpass, 20.0, fs, true);
    design_butterworth(side.lowpass, std::min(100.0, 0.4 * fs), fs, false);
  }
  {  // Unit RMS of the band-passed noise: normalize by the cascade's impulse response energy.
    EmgSide probe = emg_[0];
    double energy = 0;
    for (int i = 0; i < static_cast<int>(fs); ++i) {
      const double v = probe.lowpass.step(probe.highpass.step(i == 0 ? 1.0 : 0.0));
      energy += v * v;
    }
    for (auto& w : emg_weights_) w /= std::sqrt(energy);
  }
  line_weights_.resize(n_ch);
  Random line_rng(config_.seed ^ 0x5050505050505050ULL);
  for (Eigen::Index e = 0; e < n_ch; ++e) {
    // Electrode impedances differ, so mains pick-up is not exactly common-mode.
    line_weights_(e) = config_.line_noise_uV * (0.7 + 0.6 * line_rng.uniform());
  }
  line_phase_step_ = config_.line_hz / fs;
  if (!config_.flat_channel.empty()) {
    flat_index_ = static_cast<int>(*montage_.index_of(config_.flat_channel));
  }
  if (!config_.popping_channel.empty()) {
    popping_index_ = static_cast<int>(*montage_.index_of(config_.popping_channel));
  }
  popping_decay_ = std::exp(-1.0 / (fs * config_.popping_decay_s));
}

void SyntheticEeg::warm_up_background() {
  const int n_bg = config_.background_sources;
  // Let the slowest (0.5 Hz) background filter reach its stationary state before the first sample.
  const auto warmup = static_cast<std::int64_t>(4.0 * config_.sample_rate_hz);
  for (std::int64_t i = 0; i < warmup; ++i) {
    for (int j = 0; j < n_bg; ++j) {
      double v = rng_.gaussian();
      const Eigen::Index base = static_cast<Eigen::Index>(j * pink_sections_.size());
      for (std::size_t k = 0; k < pink_sections_.size(); ++k) {
        const Eigen::Index idx = base + static_cast<Eigen::Index>(k);
        const double y = v - pink_sections_[k].zero * pink_state_(0, idx) +
                         pink_sections_[k].pole * pink_state_(1, idx);
        pink_state_(0, idx) = v;
        pink_state_(1, idx) = y;
        v = y;
      }
    }
  }
}

void SyntheticEeg::set_erd_scale(double scale) {
  const double top = config_.erd_depth > 0 ? 1.0 / config_.erd_depth : 1.0;
  erd_scale_ = std::isfinite(scale) ? std::clamp(scale, 0.0, top) : 1.0;
}

void SyntheticEeg::generate(Eigen::Ref<Eigen::MatrixXd> out) {
  if (out.cols() != static_cast<Eigen::Index>(montage_.size())) {
    throw std::invalid_argument("SyntheticEeg::generate: output has " + std::to_string(out.cols()) +
                                " columns, the montage " + std::to_string(montage_.size()) +
                                " channels");
  }
  const double fs = config_.sample_rate_hz;
  const int n_bg = config_.background_sources;
  const std::size_t n_sec = pink_sections_.size();
  const double blink_p = config_.blink_rate_per_min / 60.0 / fs;
  const double emg_p = config_.emg_burst_rate_per_min / 60.0 / fs / 2.0;  // per side
  const double pop_p = config_.popping_rate_per_min / 60.0 / fs;
  const double erd = 1.0 - erd_scale_ * config_.erd_depth;
  const double ers = 1.0 + erd_scale_ * config_.ers_fraction;
  const double target_left = intent_ == Intent::Right ? erd : intent_ == Intent::Left ? ers : 1.0;
  const double target_right = intent_ == Intent::Left ? erd : intent_ == Intent::Right ? ers : 1.0;

  for (Eigen::Index i = 0; i < out.rows(); ++i) {
    gain_left_ += (target_left - gain_left_) * gain_step_;
    gain_right_ += (target_right - gain_right_) * gain_step_;

    for (int j = 0; j < n_bg; ++j) {
      double v = rng_.gaussian();
      const auto base = static_cast<Eigen::Index>(j * n_sec);
      for (std::size_t k = 0; k < n_sec; ++k) {
        const Eigen::Index idx = base + static_cast<Eigen::Index>(k);
        const double y = v - pink_sections_[k].zero * pink_state_(0, idx) +
                         pink_sections_[k].pole * pink_state_(1, idx);
        pink_state_(0, idx) = v;
        pink_state_(1, idx) = y;
        v = y;
      }
      sources_(j) = pink_gain_ * v;
    }
    sources_(n_bg + 0) = alpha_[0].step(rng_);
    sources_(n_bg + 1) = alpha_[1].step(rng_);
    sources_(n_bg + 2) = gain_left_ * mu_[0].step(rng_);
    sources_(n_bg + 3) = gain_right_ * mu_[1].step(rng_);
    sources_(n_bg + 4) = gain_left_ * beta_[0].step(rng_);
    sources_(n_bg + 5) = gain_right_ * beta_[1].step(rng_);
    sample_.noalias() = mixing_ * sources_;

    if (blink_p > 0) {
      if (blink_remaining_ == 0 && blink_rng_.uniform() < blink_p) {
        blink_length_ = std::max<std::int64_t>(
            1, std::llround(config_.blink_duration_s * fs * (0.75 + 0.5 * blink_rng_.uniform())));
        blink_remaining_ = blink_length_;
      }
      if (blink_remaining_ > 0) {
        const double t = static_cast<double>(blink_length_ - blink_remaining_) / blink_length_;
        const double s = std::sin(std::numbers::pi * t);
        sample_ += (s * s) * blink_weights_;
        --blink_remaining_;
      }
    }
    if (emg_p > 0) {
      for (int side = 0; side < 2; ++side) {
        EmgSide& m = emg_[side];
        // The muscle noise runs continuously so the filters stay in their steady state.
        const double noise = m.lowpass.step(m.highpass.step(emg_rng_.gaussian()));
        if (m.remaining == 0 && emg_rng_.uniform() < emg_p) {
          m.length = std::max<std::int64_t>(
              1, std::llround(config_.emg_burst_duration_s * fs * (0.5 + emg_rng_.uniform())));
          m.remaining = m.length;
        }
        if (m.remaining > 0) {
          const double t = static_cast<double>(m.length - m.remaining) / m.length;
          const double s = std::sin(std::numbers::pi * t);
          // sin^2 envelope has mean 1/2; sqrt(2) keeps the in-burst RMS at emg_uV.
          sample_ += (std::numbers::sqrt2 * s * s * noise) * emg_weights_[side];
          --m.remaining;
        }
      }
    }
    if (config_.line_noise_uV > 0) {
      const double cycles = static_cast<double>(sample_index_) * line_phase_step_;
      const double phase = kTwoPi * (cycles - std::floor(cycles));
      sample_ += std::sin(phase) * line_weights_;
    }
    if (popping_index_ >= 0) {
      popping_offset_ *= popping_decay_;
      if (pop_p > 0 && pop_rng_.uniform() < pop_p) {
        popping_offset_ += pop_rng_.uniform() < 0.5 ? -config_.popping_uV : config_.popping_uV;
      }
      sample_(popping_index_) += popping_offset_;
    }
    if (config_.sensor_noise_uV > 0) {
      for (Eigen::Index e = 0; e < sample_.size(); ++e) {
        sample_(e) += config_.sensor_noise_uV * rng_.gaussian();
      }
    }
    if (flat_index_ >= 0) sample_(flat_index_) = 0.0;
    out.row(i) = sample_.transpose();
    ++sample_index_;
  }
}

}  // namespace mindstep::eeg
