#include "decoder/covariance_dataset.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "decoder/covariance_recursion.h"
#include "decoder/symmetric_features.h"

namespace mindstep::decoder {
namespace {

// The epochs' step ranges from the source times of the steps, into ds.trials; counts the cues
// whose epoch runs past the end of their recording in ds.dropped_trials.
void add_epoch_spans(const std::vector<PreprocessedSignal>& signals,
                     const std::vector<CalibrationTrial>& trials, std::size_t n,
                     const DatasetConfig& config, CovarianceDataset& ds) {
  for (const auto& t : trials) {
    if (t.recording >= signals.size()) {
      throw std::invalid_argument("dataset: trial refers to recording " +
                                  std::to_string(t.recording) + " of " +
                                  std::to_string(signals.size()));
    }
    const auto& sig = signals[t.recording];
    if (static_cast<std::size_t>(sig.x.cols()) != n) {
      throw std::invalid_argument("dataset: signal has " + std::to_string(sig.x.cols()) +
                                  " channels, expected " + std::to_string(n));
    }
    const double start = t.onset_s + config.epoch_start_s;
    const double stop = start + (config.epoch_length_s > 0 ? config.epoch_length_s : t.duration_s);
    const auto first = std::lower_bound(sig.time_s.begin(), sig.time_s.end(), start);
    const auto last = std::lower_bound(sig.time_s.begin(), sig.time_s.end(), stop);
    // Only complete epochs: a trial cut by the end of the recording would bias the summaries.
    const double step_s = 1.0 / sig.rate_hz;
    if (sig.time_s.empty() || sig.time_s.back() + step_s < stop || last <= first) {
      ++ds.dropped_trials;
      continue;
    }
    ds.trials.push_back({t, first - sig.time_s.begin(), last - sig.time_s.begin()});
  }
}

}  // namespace

CovarianceDataset build_dataset(const std::vector<PreprocessedSignal>& signals,
                                const std::vector<CalibrationTrial>& trials,
                                const std::vector<std::string>& channels,
                                const DatasetConfig& config, const StopCheck& stop) {
  if (config.sample_stride == 0) throw std::invalid_argument("dataset: sample_stride must be > 0");
  if (!(config.epoch_length_s >= 0)) {
    throw std::invalid_argument("dataset: epoch_length_s must be >= 0, got " +
                                std::to_string(config.epoch_length_s));
  }
  const std::size_t n = channels.size();
  const auto d = static_cast<Eigen::Index>(svec_size(n));
  CovarianceDataset ds;
  ds.channels = channels;
  ds.config = config;

  add_epoch_spans(signals, trials, n, config, ds);
  if (ds.trials.empty()) throw std::invalid_argument("dataset: no complete labelled trial found");

  std::size_t n_rows = 0;
  for (const auto& s : ds.trials) {
    n_rows += static_cast<std::size_t>(s.end_step - s.first_step +
                                       static_cast<Eigen::Index>(config.sample_stride) - 1) /
              config.sample_stride;
  }
  const auto nt = static_cast<Eigen::Index>(ds.trials.size());
  ds.samples.resize(static_cast<Eigen::Index>(n_rows), d);
  ds.sample_label.resize(static_cast<Eigen::Index>(n_rows));
  ds.sample_trial.resize(n_rows);
  ds.trial_mean_cov = Eigen::MatrixXd::Zero(nt, d);
  ds.trial_end_cov = Eigen::MatrixXd::Zero(nt, d);
  ds.trial_epoch_cov = Eigen::MatrixXd::Zero(nt, d);

  // Trials sorted by (recording, first step) so each recording's recursion runs once.
  std::vector<std::size_t> order(ds.trials.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const auto& ta = ds.trials[a];
    const auto& tb = ds.trials[b];
    return ta.trial.recording != tb.trial.recording ? ta.trial.recording < tb.trial.recording
                                                    : ta.first_step < tb.first_step;
  });
  // Row offsets per trial (in the trials' original order, so rows group by trial).
  std::vector<Eigen::Index> row_of(ds.trials.size());
  {
    Eigen::Index r = 0;
    for (std::size_t i = 0; i < ds.trials.size(); ++i) {
      row_of[i] = r;
      r += (ds.trials[i].end_step - ds.trials[i].first_step +
            static_cast<Eigen::Index>(config.sample_stride) - 1) /
           static_cast<Eigen::Index>(config.sample_stride);
    }
  }

  Eigen::VectorXd buf(d), acc_mean(d);
  Eigen::MatrixXd outer(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
  std::size_t oi = 0;
  while (oi < order.size()) {
    const std::size_t rec = ds.trials[order[oi]].trial.recording;
    const auto& sig = signals[rec];
    CovarianceRecursion cov(n, config.covariance_window);
    Eigen::VectorXd xt(static_cast<Eigen::Index>(n));
    Eigen::Index step = 0;
    for (; oi < order.size() && ds.trials[order[oi]].trial.recording == rec; ++oi) {
      const std::size_t ti = order[oi];
      stop.poll("building the covariance dataset");
      const TrialSpan& span = ds.trials[ti];
      // Trials of a recording may overlap in principle; the recursion never rewinds, so an
      // overlapping trial restarts it from the beginning of the recording.
      if (span.first_step < step) {
        cov.reset();
        step = 0;
      }
      for (; step < span.first_step; ++step) {
        xt = sig.x.row(step).transpose();
        cov.update(xt.data());
      }
      acc_mean.setZero();
      outer.setZero();
      Eigen::Index row = row_of[ti];
      for (; step < span.end_step; ++step) {
        xt = sig.x.row(step).transpose();
        cov.update(xt.data());
        svec_lower(cov.lower(), buf.data());
        acc_mean += buf;
        outer.selfadjointView<Eigen::Lower>().rankUpdate(xt);
        if ((step - span.first_step) % static_cast<Eigen::Index>(config.sample_stride) == 0) {
          svec_lower(cov.lower(), buf.data());
          ds.samples.row(row) = buf.transpose();
          ds.sample_label(row) = span.trial.label;
          ds.sample_trial[static_cast<std::size_t>(row)] = ti;
          ++row;
        }
      }
      const double len = static_cast<double>(span.end_step - span.first_step);
      ds.trial_mean_cov.row(static_cast<Eigen::Index>(ti)) = acc_mean.transpose() / len;
      svec_lower(outer, buf.data());
      ds.trial_epoch_cov.row(static_cast<Eigen::Index>(ti)) = buf.transpose() / len;
      svec_lower(cov.lower(), buf.data());
      ds.trial_end_cov.row(static_cast<Eigen::Index>(ti)) = buf.transpose();
    }
  }
  return ds;
}

}  // namespace mindstep::decoder
