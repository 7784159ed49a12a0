#pragma once
// The (C_t, k_t) pairs of eq. 4 and per-trial covariance summaries, extracted from preprocessed
// calibration recordings with the online recursion (eq. 6) run continuously over each recording.

#include <Eigen/Core>
#include <cstddef>
#include <string>
#include <vector>

#include "decoder/calibration_trials.h"
#include "decoder/preprocessor.h"
#include "decoder/stop_check.h"

namespace mindstep::decoder {

struct DatasetConfig {
  /// N of eq. 6, steps (the paper gives none). 128 (1 s at 128 Hz) keeps the online command
  /// steady: with 32 the synthetic intent script gets wrong-direction commands. For trial-wise
  /// scores on eegmmidb a CV preferred 32 (see tests/decoder/real_eeg_acceptance_test.cc).
  double covariance_window = 128.0;
  /// Epoch of a trial relative to its cue onset, s. length 0: the trial's annotated duration.
  double epoch_start_s = 0.0;
  double epoch_length_s = 0.0;
  /// Keep every stride-th 128-Hz step of an epoch as a training pair: C_t varies on the time scale
  /// N / 128 s, so neighbouring steps are near duplicates and cost time, not information.
  std::size_t sample_stride = 16;
};

struct TrialSpan {
  CalibrationTrial trial;
  Eigen::Index first_step = 0;  ///< first 128-Hz step of the epoch in its recording's signal
  Eigen::Index end_step = 0;    ///< one past the last
};

struct CovarianceDataset {
  std::vector<std::string> channels;  ///< canonical labels, order of the svec entries
  DatasetConfig config;
  std::vector<TrialSpan> trials;  ///< trials with at least one step in their epoch
  /// Cues whose epoch ran past the end of their recording (with the default epoch, the whole
  /// annotated cue of 4.1-4.2 s, that is the last cue of every 123-s eegmmidb run).
  std::size_t dropped_trials = 0;
  /// svec(C_t) (uV^2, see symmetric_features.h) of the kept steps, one row each.
  Eigen::MatrixXd samples;
  std::vector<std::size_t> sample_trial;  ///< trial index of each sample row
  Eigen::VectorXd sample_label;           ///< k_t = label of that trial
  /// Per trial: svec of the mean of C_t over the epoch, of C_t at the epoch's last step, and of
  /// the epoch covariance (1/T) sum_t x_t^T x_t (uV^2).
  Eigen::MatrixXd trial_mean_cov;
  Eigen::MatrixXd trial_end_cov;
  Eigen::MatrixXd trial_epoch_cov;

  std::size_t n_channels() const { return channels.size(); }
};

/// Builds the dataset from preprocessed recordings (signals[i] belongs to recording i of the
/// trials). Trials whose epoch falls outside the signal are dropped. Throws std::invalid_argument
/// for invalid settings or inconsistent inputs, and if no trial remains.
CovarianceDataset build_dataset(const std::vector<PreprocessedSignal>& signals,
                                const std::vector<CalibrationTrial>& trials,
                                const std::vector<std::string>& channels,
                                const DatasetConfig& config, const StopCheck& stop = {});

}  // namespace mindstep::decoder
