#include "decoder/evaluation.h"

#include <algorithm>
#include <numeric>
#include <random>
#include <stdexcept>

#include "decoder/logistic_output.h"
#include "decoder/symmetric_features.h"

namespace mindstep::decoder {

double roc_auc(const std::vector<double>& scores, const std::vector<int>& labels) {
  if (scores.size() != labels.size()) {
    throw std::invalid_argument("roc_auc: " + std::to_string(scores.size()) + " scores, " +
                                std::to_string(labels.size()) + " labels");
  }
  // Mann-Whitney U from mid-ranks: AUC = (R+ - n+(n+ + 1)/2) / (n+ n-).
  std::vector<std::size_t> idx(scores.size());
  std::iota(idx.begin(), idx.end(), 0);
  std::sort(idx.begin(), idx.end(), [&](auto a, auto b) { return scores[a] < scores[b]; });
  double rank_sum = 0;
  std::size_t n_plus = 0;
  for (std::size_t i = 0; i < idx.size();) {
    std::size_t j = i;
    while (j < idx.size() && scores[idx[j]] == scores[idx[i]]) ++j;
    const double mid = 0.5 * static_cast<double>(i + 1 + j);  // ranks i+1 .. j
    for (std::size_t q = i; q < j; ++q) {
      if (labels[idx[q]] > 0) {
        rank_sum += mid;
        ++n_plus;
      }
    }
    i = j;
  }
  const std::size_t n_minus = scores.size() - n_plus;
  if (n_plus == 0 || n_minus == 0) throw std::invalid_argument("roc_auc: need both classes");
  const double np = static_cast<double>(n_plus), nm = static_cast<double>(n_minus);
  return (rank_sum - np * (np + 1) / 2) / (np * nm);
}

std::vector<std::size_t> stratified_folds(const std::vector<int>& labels, std::size_t folds,
                                          std::uint64_t seed) {
  if (folds < 2) throw std::invalid_argument("stratified_folds: folds must be >= 2");
  std::mt19937_64 rng(seed);
  std::vector<std::size_t> fold(labels.size());
  std::size_t next = 0;  // continue the round-robin across classes to balance fold sizes
  for (const int cls : {+1, -1}) {
    std::vector<std::size_t> members;
    for (std::size_t i = 0; i < labels.size(); ++i) {
      if ((labels[i] > 0) == (cls > 0)) members.push_back(i);
    }
    if (members.size() < folds) {
      throw std::invalid_argument("stratified_folds: class " + std::to_string(cls) + " has " +
                                  std::to_string(members.size()) + " trials, fewer than " +
                                  std::to_string(folds) + " folds");
    }
    std::shuffle(members.begin(), members.end(), rng);
    for (const std::size_t m : members) fold[m] = next++ % folds;
  }
  return fold;
}

const TrialwiseFigures& EvaluationReport::figures(TrialScore s) const {
  switch (s) {
    case TrialScore::kMeanLogit:
      return mean_logit;
    case TrialScore::kEndLogit:
      return end_logit;
    case TrialScore::kEpochCovariance:
      return epoch_covariance;
  }
  return mean_logit;
}

namespace {
TrialwiseFigures figures_of(const std::vector<double>& s, const std::vector<int>& l,
                            const std::vector<std::size_t>& fold, std::size_t folds) {
  TrialwiseFigures f;
  f.pooled_auc = roc_auc(s, l);
  for (std::size_t k = 0; k < folds; ++k) {
    std::vector<double> fs;
    std::vector<int> fl;
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (fold[i] == k) {
        fs.push_back(s[i]);
        fl.push_back(l[i]);
      }
    }
    f.auc += roc_auc(fs, fl) / static_cast<double>(folds);  // stratified: both classes present
  }
  std::size_t ok = 0;
  for (std::size_t i = 0; i < s.size(); ++i) ok += (s[i] > 0) == (l[i] > 0) ? 1 : 0;
  f.accuracy = static_cast<double>(ok) / static_cast<double>(s.size());
  return f;
}
}  // namespace

EvaluationReport cross_validate(const CovarianceDataset& ds,
                                const std::vector<PreprocessedSignal>& signals,
                                const TrainerConfig& trainer, const EvaluationConfig& config) {
  validate(config.hysteresis);
  const std::size_t nt = ds.trials.size();
  std::vector<int> labels(nt);
  for (std::size_t i = 0; i < nt; ++i) labels[i] = ds.trials[i].trial.label;
  const auto fold = stratified_folds(labels, config.folds, config.seed);

  EvaluationReport rep;
  rep.n_trials = nt;
  rep.labels = labels;
  for (const int l : labels) (l > 0 ? rep.n_plus : rep.n_minus) += 1;
  rep.scores.assign(nt, 0.0);
  std::vector<double> end_scores(nt), epoch_scores(nt);
  std::size_t sample_ok = 0, sample_total = 0;
  double rank_sum = 0;
  double test_steps = 0;
  const std::size_t n = ds.n_channels();

  for (std::size_t f = 0; f < config.folds; ++f) {
    std::vector<std::size_t> train_trials, test_trials;
    trainer.stop.poll("cross-validating");
    for (std::size_t i = 0; i < nt; ++i) (fold[i] == f ? test_trials : train_trials).push_back(i);
    const DecoderModel model = train_on_dataset(ds, train_trials, trainer);
    const Eigen::VectorXd wv = svec(model.w) / model.feature_scale;
    rank_sum += static_cast<double>(model.training.rank);
    for (const std::size_t i : test_trials) {
      const auto row = static_cast<Eigen::Index>(i);
      rep.scores[i] = ds.trial_mean_cov.row(row).dot(wv) + model.b;
      end_scores[i] = ds.trial_end_cov.row(row).dot(wv) + model.b;
      epoch_scores[i] = ds.trial_epoch_cov.row(row).dot(wv) + model.b;
    }
    for (std::size_t r = 0; r < ds.sample_trial.size(); ++r) {
      if (fold[ds.sample_trial[r]] != f) continue;
      const double a = ds.samples.row(static_cast<Eigen::Index>(r)).dot(wv) + model.b;
      sample_ok += (a > 0) == (ds.sample_label(static_cast<Eigen::Index>(r)) > 0) ? 1 : 0;
      ++sample_total;
    }
    // Command statistics: run eq. 6/3/7 over each recording holding test trials.
    std::vector<std::vector<const TrialSpan*>> by_rec(signals.size());
    for (const std::size_t i : test_trials) {
      by_rec[ds.trials[i].trial.recording].push_back(&ds.trials[i]);
    }
    for (std::size_t rec = 0; rec < signals.size(); ++rec) {
      if (by_rec[rec].empty()) continue;
      IncrementalLogit logit(model.w / model.feature_scale, model.b, model.covariance_window);
      Hysteresis hyst(config.hysteresis);
      const auto& x = signals[rec].x;
      Eigen::Index last = 0;
      for (const auto* s : by_rec[rec]) last = std::max(last, s->end_step);
      std::vector<int> expected(static_cast<std::size_t>(last), 0);
      for (const auto* s : by_rec[rec]) {
        for (Eigen::Index t = s->first_step; t < s->end_step; ++t) {
          expected[static_cast<std::size_t>(t)] = s->trial.label * config.hysteresis.plus_command;
        }
        test_steps += static_cast<double>(s->end_step - s->first_step);
      }
      Eigen::VectorXd xt(static_cast<Eigen::Index>(n));
      for (Eigen::Index t = 0; t < last; ++t) {
        xt = x.row(t).transpose();
        const double a = logit.update(xt.data());
        const int c = hyst.update(probability_plus(a), probability_minus(a));
        const int e = expected[static_cast<std::size_t>(t)];
        if (e != 0 && c != 0) {
          ++rep.commands;
          if (c != e) ++rep.wrong_direction_commands;
        }
      }
    }
  }
  rep.mean_logit = figures_of(rep.scores, labels, fold, config.folds);
  rep.end_logit = figures_of(end_scores, labels, fold, config.folds);
  rep.epoch_covariance = figures_of(epoch_scores, labels, fold, config.folds);
  rep.mean_rank = rank_sum / static_cast<double>(config.folds);
  rep.sample_accuracy =
      sample_total ? static_cast<double>(sample_ok) / static_cast<double>(sample_total) : 0.0;
  const double rate = signals.empty() ? 128.0 : signals.front().rate_hz;
  rep.test_minutes = test_steps / rate / 60.0;
  rep.commands_per_minute = rep.test_minutes > 0 ? rep.commands / rep.test_minutes : 0.0;
  return rep;
}

EvaluationReport cross_validate(const std::vector<eeg::Recording>& recordings,
                                const TrainerConfig& trainer, const EvaluationConfig& config) {
  const CalibrationData data = prepare_calibration(recordings, trainer);
  return cross_validate(data.dataset, data.signals, trainer, config);
}

}  // namespace mindstep::decoder
