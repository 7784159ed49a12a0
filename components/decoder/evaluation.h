#pragma once
// Cross-validated evaluation of the decoder on labelled recordings: trial-wise ROC AUC and
// accuracy, sample-wise accuracy, and the command statistics of eq. 7 at a P_thresh.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "decoder/covariance_dataset.h"
#include "decoder/hysteresis.h"
#include "decoder/trainer.h"
#include "eeg/recording.h"

namespace mindstep::decoder {

/// ROC AUC of scores for labels (+1 positive, -1 negative) by the Mann-Whitney statistic (ties
/// count 1/2). Throws std::invalid_argument on size mismatch or a missing class.
double roc_auc(const std::vector<double>& scores, const std::vector<int>& labels);

/// Fold index (0..folds-1) per item, stratified by label (each class dealt round-robin after a
/// seeded shuffle). Throws std::invalid_argument if folds < 2 or a class has fewer items.
std::vector<std::size_t> stratified_folds(const std::vector<int>& labels, std::size_t folds,
                                          std::uint64_t seed);

/// How a trial is scored for the trial-wise figures (all are tr(W^T C)/scale + b for some C).
enum class TrialScore {
  kMeanLogit,        ///< mean of a_t over the epoch (= the logit of the mean C_t)
  kEndLogit,         ///< a_t at the epoch's last step
  kEpochCovariance,  ///< C = (1/T) sum x_t^T x_t over the epoch (no recursion)
};

struct EvaluationConfig {
  std::size_t folds = 5;
  std::uint64_t seed = 1;
  HysteresisConfig hysteresis;  ///< for the command statistics
};

struct TrialwiseFigures {
  /// Mean over folds of the AUC within each test fold (the MOABB figure; insensitive to the
  /// fold-to-fold shifts of b that bias a pooled AUC downwards when W carries little).
  double auc = 0.0;
  double pooled_auc = 0.0;  ///< AUC of all test-fold scores pooled
  double accuracy = 0.0;    ///< sign(score) == label, pooled
};

struct EvaluationReport {
  std::size_t n_trials = 0, n_plus = 0, n_minus = 0;
  TrialwiseFigures mean_logit, end_logit, epoch_covariance;  ///< pooled over the test folds
  double mean_rank = 0.0;        ///< rank of W, mean over the fold models
  double sample_accuracy = 0.0;  ///< kept test steps, sign(a_t) == k_t
  /// Commands of eq. 7 inside test epochs, the hysteresis running over whole recordings.
  std::size_t commands = 0;
  std::size_t wrong_direction_commands = 0;  ///< command sign opposite to the trial's class
  double test_minutes = 0.0;
  double commands_per_minute = 0.0;
  std::vector<double> scores;  ///< per trial, TrialScore::kMeanLogit, from its test fold
  std::vector<int> labels;

  const TrialwiseFigures& figures(TrialScore s) const;
};

/// K-fold CV over the dataset's trials. Each fold trains on the other folds' trials only (feature
/// scale included); preprocessing is causal and fixed, never fitted. `signals` are those the
/// dataset was built from (for the command statistics). Throws std::invalid_argument as
/// stratified_folds or the trainer.
EvaluationReport cross_validate(const CovarianceDataset& dataset,
                                const std::vector<PreprocessedSignal>& signals,
                                const TrainerConfig& trainer, const EvaluationConfig& config);

/// Convenience: preprocess the recordings, take trials from their annotations, cross-validate.
EvaluationReport cross_validate(const std::vector<eeg::Recording>& recordings,
                                const TrainerConfig& trainer, const EvaluationConfig& config);

}  // namespace mindstep::decoder
