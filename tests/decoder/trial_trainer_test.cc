// Training the selectable decoders from recordings: the exported online model computes the
// offline classifier's score, selected-online reports a CV AUC, methods without an online form
// are refused, and the epochs are shifted by the causal chain's delay.
#include "decoder/trial_trainer.h"

#include <gtest/gtest.h>

#include <random>

#include "decoder/decoder_registry.h"
#include "decoder/trial_epochs.h"
#include "eeg/synthetic_eeg.h"

namespace mindstep::decoder {
namespace {

// Two 2-minute runs of synthetic 64-channel EEG at 160 Hz: 2 s rest, then a 4-s T1 (left) or
// T2 (right) cue whose imagery the generator expresses as ERD.
std::vector<eeg::Recording> synthetic_runs() {
  eeg::SyntheticEegConfig cfg;
  cfg.sample_rate_hz = 160.0;
  eeg::SyntheticEeg gen(cfg);
  std::mt19937 rng(8);
  std::vector<eeg::Recording> runs;
  for (int r = 0; r < 2; ++r) {
    eeg::Recording rec;
    rec.source = "synthetic";
    rec.sample_rate_hz = 160.0;
    rec.labels = gen.montage().labels();
    rec.units.assign(rec.labels.size(), "uV");
    rec.samples.resize(20 * 960, static_cast<Eigen::Index>(rec.labels.size()));
    for (int t = 0; t < 20; ++t) {
      gen.set_intent(eeg::Intent::Rest);
      gen.generate(rec.samples.middleRows(t * 960, 320));
      const bool left = (t + static_cast<int>(rng() % 2)) % 2 == 0;
      rec.annotations.push_back({(t * 960 + 320) / 160.0, 4.0, left ? "T1" : "T2"});
      gen.set_intent(left ? eeg::Intent::Left : eeg::Intent::Right);
      gen.generate(rec.samples.middleRows(t * 960 + 320, 640));
    }
    runs.push_back(std::move(rec));
  }
  return runs;
}

// 16 sensorimotor channels keep the eq. 4 solves (an eigen-decomposition per step) fast.
EpochConfig motor_epochs() {
  EpochConfig e;
  e.channels = {"FC5", "FC3", "FC1", "FCz", "FC2", "FC4", "C5",  "C3",
                "C1",  "Cz",  "C2",  "C4",  "C6",  "CP3", "CPz", "CP4"};
  return e;
}

TEST(TrialTrainer, ExportedModelsScoreAsTheOfflineClassifier) {
  const auto runs = synthetic_runs();
  const EpochSet set = epoch_covariances(runs, motor_epochs());
  ASSERT_EQ(set.trials.size(), 40u);
  EXPECT_EQ(set.dropped, 0u);
  for (const char* method : {"csp-lda", "paper-whitened"}) {
    TrialTrainerConfig tc;
    tc.method = method;
    tc.epochs = motor_epochs();
    const TrialTraining t = train_trial_decoder(runs, tc);
    EXPECT_EQ(t.model.method, method);
    EXPECT_EQ(t.model.kind,
              std::string(method) == "csp-lda" ? ModelKind::kCspLda : ModelKind::kCovarianceLogit);
    auto offline = make_trial_classifier(method);
    offline->fit(set.trials);
    for (std::size_t i = 0; i < 5; ++i) {
      const double s = offline->score(set.trials.covs[i]);
      EXPECT_NEAR(t.model.logit(set.trials.covs[i]), s, 1e-6 * (1 + std::abs(s))) << method;
    }
  }
}

TEST(TrialTrainer, SelectedOnlineReportsItsCvAucAndOfflineOnlyMethodsAreRefused) {
  const auto runs = synthetic_runs();
  TrialTrainerConfig tc;
  tc.epochs = motor_epochs();
  const TrialTraining t = train_trial_decoder(runs, tc);
  EXPECT_GT(t.model.calibration_cv_auc, 0.8) << t.description;  // the synthetic user is decodable
  EXPECT_NE(t.description.find("CV AUC"), std::string::npos);
  tc.method = "ts-lr";
  EXPECT_THROW(train_trial_decoder(runs, tc), std::invalid_argument);
}

// The calibration CV of a method is the CV of a fresh classifier on the same trials and folds
// (recomputed here with cross_validate_trials), and selected-online reports its selection's.
TEST(TrialTrainer, CalibrationCvFiguresAreTheMethodsCv) {
  const auto runs = synthetic_runs();
  TrialTrainerConfig tc;
  tc.method = "csp-lda";
  tc.epochs = motor_epochs();
  EXPECT_EQ(train_trial_decoder(runs, tc).calibration_cv.auc, 0.0);  // cv_folds 0: none
  tc.cv_folds = 4;
  tc.cv_seed = 3;
  const TrialTraining t = train_trial_decoder(runs, tc);
  const EpochSet set = epoch_covariances(runs, motor_epochs());
  const CvFigures expected =
      cross_validate_trials(*make_trial_classifier("csp-lda"), set.trials, 4, 3);
  EXPECT_DOUBLE_EQ(t.calibration_cv.auc, expected.auc);
  EXPECT_DOUBLE_EQ(t.calibration_cv.accuracy, expected.accuracy);
  EXPECT_EQ(t.calibration_cv.fold_auc.size(), 4u);
  EXPECT_DOUBLE_EQ(t.model.calibration_cv_auc, expected.auc);
  EXPECT_GT(t.calibration_cv.accuracy, 0.7);

  tc.method = "selected-online";
  const TrialTraining s = train_trial_decoder(runs, tc);
  EXPECT_DOUBLE_EQ(s.calibration_cv.auc, s.model.calibration_cv_auc);
  EXPECT_GT(s.calibration_cv.accuracy, 0.5);
  EXPECT_EQ(s.calibration_cv.fold_auc.size(), 5u);  // the selection's own 5 folds
}

TEST(TrialEpochs, TheChainDelayIsTheResamplerPlusTheBandPassGroupDelay) {
  const auto p = EpochConfig::moabb_preprocessing();
  const double d160 = chain_delay_s(p, 160.0);
  EXPECT_GT(d160, 0.12);  // the resampler's FIR alone is 0.114 s at 160 Hz in, 128 Hz out
  EXPECT_LT(d160, 0.2);
  EXPECT_NEAR(chain_delay_s(p, 2048.0), d160, 0.01);  // a property of the band, not the rate
}

}  // namespace
}  // namespace mindstep::decoder
