#include "decoder/trial_epochs.h"

#include <cmath>
#include <complex>
#include <stdexcept>

#include "decoder/covariance_dataset.h"
#include "decoder/symmetric_features.h"
#include "decoder/trainer.h"

namespace mindstep::decoder {

PreprocessingConfig EpochConfig::moabb_preprocessing() {
  PreprocessingConfig p;
  p.band.low_hz = 8.0;
  p.band.high_hz = 32.0;
  p.spatial.laplacian = false;
  p.spatial.common_average = false;
  return p;
}

namespace {

// Phase of the band-pass cascade at f (rad), for the group delay by central differences.
double cascade_phase(const std::vector<Biquad>& sections, double rate_hz, double f) {
  const std::complex<double> z1 = std::polar(1.0, -2.0 * M_PI * f / rate_hz);
  std::complex<double> h = 1.0;
  for (const auto& s : sections) {
    h *= (s.b0 + s.b1 * z1 + s.b2 * z1 * z1) / (1.0 + s.a1 * z1 + s.a2 * z1 * z1);
  }
  return std::arg(h);
}

}  // namespace

double chain_delay_s(const PreprocessingConfig& p, double stream_rate_hz) {
  const std::vector<std::string> one = {"Cz"};
  const Preprocessor pre(p, one, one, stream_rate_hz);
  const auto sections = design_butterworth_bandpass(p.band, stream_rate_hz);
  const double f0 = std::sqrt(p.band.low_hz * p.band.high_hz), df = 0.01;
  double dphi = cascade_phase(sections, stream_rate_hz, f0 + df) -
                cascade_phase(sections, stream_rate_hz, f0 - df);
  while (dphi > M_PI) dphi -= 2 * M_PI;  // unwrap the small step
  while (dphi < -M_PI) dphi += 2 * M_PI;
  return pre.resampler_delay_s() - dphi / (2.0 * M_PI * 2.0 * df);
}

EpochSet epoch_covariances(const std::vector<eeg::Recording>& recordings, const EpochConfig& config,
                           const StopCheck& stop) {
  if (!(config.length_s > 0)) throw std::invalid_argument("epochs: length_s must be > 0");
  TrainerConfig tc;
  tc.channels = config.channels;
  tc.preprocessing = config.preprocessing;
  const auto channels = training_channels(recordings, tc);
  std::vector<PreprocessedSignal> signals;
  std::vector<CalibrationTrial> cues;
  for (std::size_t i = 0; i < recordings.size(); ++i) {
    signals.push_back(preprocess_recording(config.preprocessing, channels, recordings[i], stop));
    const auto t = calibration_trials(recordings[i], config.labels, i);
    cues.insert(cues.end(), t.begin(), t.end());
  }
  DatasetConfig dc;
  const double delay = config.compensate_delay && !recordings.empty()
                           ? chain_delay_s(config.preprocessing, recordings.front().sample_rate_hz)
                           : 0.0;
  dc.epoch_start_s = config.start_s + delay;
  dc.epoch_length_s = config.length_s;
  dc.sample_stride = 1u << 20;  // only the epoch covariances are used: one C_t row per trial
  const CovarianceDataset ds = build_dataset(signals, cues, channels, dc, stop);
  EpochSet out;
  out.channels = channels;
  out.cues = cues.size();
  out.dropped = cues.size() - ds.trials.size();
  out.delay_s = delay;
  const std::size_t n = channels.size();
  Eigen::Index steps = 0;
  for (std::size_t i = 0; i < ds.trials.size(); ++i) {
    out.trials.covs.push_back(from_svec(ds.trial_epoch_cov.row(static_cast<Eigen::Index>(i)), n));
    out.trials.labels.push_back(ds.trials[i].trial.label);
    steps = std::max(steps, ds.trials[i].end_step - ds.trials[i].first_step);
  }
  out.trials.n_samples = static_cast<double>(steps);
  return out;
}

}  // namespace mindstep::decoder
