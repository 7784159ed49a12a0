#include "decoder/covariance_dataset.h"

#include <gtest/gtest.h>

#include <random>

#include "decoder/covariance_recursion.h"
#include "decoder/symmetric_features.h"

namespace mindstep::decoder {
namespace {

eeg::Recording small_recording() {
  eeg::Recording r;
  r.source = "hand-made";
  r.sample_rate_hz = 256;
  r.labels = {"C3", "Cz", "C4", "Status"};
  r.units = {"uV", "uV", "uV", ""};
  std::mt19937 rng(1);
  std::normal_distribution<double> g(0, 20);
  r.samples.resize(256 * 30, 4);
  for (Eigen::Index i = 0; i < r.samples.size(); ++i) r.samples.data()[i] = g(rng);
  r.annotations = {{1.0, 4.0, "T0"},  {5.0, 4.0, "T1"},  {12.0, 0.0, "T2"},
                   {14.0, 3.0, "T0"}, {20.0, 4.0, "T1"}, {28.5, 4.0, "T2"}};
  return r;
}

TEST(CalibrationTrials, FromAnnotations) {
  const auto trials = calibration_trials(small_recording(), CalibrationLabels{}, 3);
  ASSERT_EQ(trials.size(), 4u);
  EXPECT_EQ(trials[0].label, 1);
  EXPECT_EQ(trials[0].onset_s, 5.0);
  EXPECT_EQ(trials[1].label, -1);
  EXPECT_EQ(trials[1].duration_s, 2.0);  // no duration: until the next annotation
  EXPECT_EQ(trials[3].recording, 3u);
  CalibrationLabels both;
  both.minus_texts = {"T1"};
  EXPECT_THROW(calibration_trials(small_recording(), both), std::invalid_argument);
}

TEST(CovarianceDataset, SamplesAreTheOnlineRecursionAtEpochSteps) {
  const auto rec = small_recording();
  const std::vector<std::string> channels = {"C3", "Cz", "C4"};
  PreprocessingConfig pre;
  pre.spatial.laplacian = false;  // three distant electrodes have no neighbours anyway
  const auto sig = preprocess_recording(pre, channels, rec);
  DatasetConfig cfg;
  cfg.covariance_window = 32;
  cfg.sample_stride = 5;
  cfg.epoch_start_s = 0.5;
  cfg.epoch_length_s = 2.0;
  const auto trials = calibration_trials(rec, CalibrationLabels{}, 0);
  const auto ds = build_dataset({sig}, trials, channels, cfg);
  ASSERT_EQ(ds.trials.size(), 3u);  // the trial at 28.5 s has no complete epoch
  const Eigen::Index expected_rows = 3 * ((256 + 4) / 5);  // 2 s at 128 Hz, every 5th step
  ASSERT_EQ(ds.samples.rows(), expected_rows);

  CovarianceRecursion cov(3, 32);
  std::vector<Eigen::VectorXd> all;
  for (Eigen::Index t = 0; t < sig.x.rows(); ++t) {
    const Eigen::VectorXd x = sig.x.row(t).transpose();
    cov.update(x.data());
    all.push_back(svec(cov.covariance()));
  }
  Eigen::Index row = 0;
  for (std::size_t k = 0; k < ds.trials.size(); ++k) {
    const auto& span = ds.trials[k];
    EXPECT_GE(sig.time_s[static_cast<std::size_t>(span.first_step)], span.trial.onset_s + 0.5);
    EXPECT_LT(sig.time_s[static_cast<std::size_t>(span.first_step - 1)], span.trial.onset_s + 0.5);
    EXPECT_EQ(span.end_step - span.first_step, 256);
    Eigen::VectorXd mean = Eigen::VectorXd::Zero(6);
    Eigen::MatrixXd outer = Eigen::MatrixXd::Zero(3, 3);
    for (Eigen::Index t = span.first_step; t < span.end_step; ++t) {
      mean += all[static_cast<std::size_t>(t)] / 256.0;
      outer += sig.x.row(t).transpose() * sig.x.row(t) / 256.0;
      if ((t - span.first_step) % 5 == 0) {
        ASSERT_LT((ds.samples.row(row).transpose() - all[static_cast<std::size_t>(t)]).norm(),
                  1e-9 * all[static_cast<std::size_t>(t)].norm());
        EXPECT_EQ(ds.sample_label(row), span.trial.label);
        EXPECT_EQ(ds.sample_trial[static_cast<std::size_t>(row)], k);
        ++row;
      }
    }
    EXPECT_LT((ds.trial_mean_cov.row(static_cast<Eigen::Index>(k)).transpose() - mean).norm(),
              1e-9 * mean.norm());
    EXPECT_LT(
        (ds.trial_epoch_cov.row(static_cast<Eigen::Index>(k)).transpose() - svec(outer)).norm(),
        1e-9 * outer.norm());
    EXPECT_LT((ds.trial_end_cov.row(static_cast<Eigen::Index>(k)).transpose() -
               all[static_cast<std::size_t>(span.end_step - 1)])
                  .norm(),
              1e-9 * mean.norm());
  }
}

}  // namespace
}  // namespace mindstep::decoder
