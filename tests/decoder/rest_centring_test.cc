// Rest centring (rest_centring.h): the median online logit at rest, from outputs 2N steps into a
// rest annotation, and the trainer's bias shifted by it.
//
// The recordings are seeded white noise on C3 and C4 at 160 Hz, the model a = tr(W C) with
// W = diag(wc3, wc4): in a steady state the logit is g (wc3 s3^2 + wc4 s4^2), g being the share
// of white-noise power the 8-32 Hz chain passes, measured here on a recording of its own. Eq. 6
// forgets the trial before a rest as e^(-s) (s in time constants of N steps), which the expected
// medians below include.
#include "decoder/rest_centring.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "decoder/decoder_model.h"
#include "decoder/online_decoder.h"
#include "decoder/trial_epochs.h"
#include "decoder/trial_trainer.h"

namespace mindstep::decoder {
namespace {

constexpr double kRate = 160.0;

// 12 blocks of 4-s rest ("T0") then 4-s trial ("T1"/"T2", standard deviation 1 on C3, 2 on C4);
// rest noise of standard deviation s3 on C3 and s4 on C4.
eeg::Recording noise_recording(double s3, double s4, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0.0, 1.0);
  eeg::Recording rec;
  rec.source = "noise";
  rec.sample_rate_hz = kRate;
  rec.labels = {"C3", "C4"};
  rec.units = {"uV", "uV"};
  const int block = static_cast<int>(4 * kRate);
  rec.samples.resize(24 * block, 2);
  for (int b = 0; b < 24; ++b) {
    const bool rest = b % 2 == 0;
    rec.annotations.push_back(
        {b * 4.0, 4.0, rest ? "T0" : (b % 4 == 1 ? std::string("T1") : std::string("T2"))});
    for (int i = b * block; i < (b + 1) * block; ++i) {
      rec.samples(i, 0) = (rest ? s3 : 1.0) * n(rng);
      rec.samples(i, 1) = (rest ? s4 : 2.0) * n(rng);
    }
  }
  return rec;
}

DecoderModel diagonal_model(double w3, double w4) {
  DecoderModel m;
  m.kind = ModelKind::kCovarianceLogit;
  m.channels = {"C3", "C4"};
  m.preprocessing = EpochConfig::moabb_preprocessing();
  m.covariance_window = 128.0;
  m.w = Eigen::Vector2d(w3, w4).asDiagonal();
  m.b = 0.0;
  return m;
}

const std::vector<std::string> kRest{"T0"};

TEST(RestCentring, MedianRestLogitIsTheChainsNoisePowerAndNoTrialLeaksIn) {
  // g: the passed share of unit white noise, from a recording that is rest throughout.
  eeg::Recording flat = noise_recording(1.0, 1.0, 1);
  flat.annotations = {{0.0, flat.duration_s(), "T0"}};
  const double g = rest_logits(diagonal_model(1.0, 0.0), {flat}, kRest).median;
  EXPECT_GT(g, 0.3 * 24.0 / 80.0);  // the band is 24 Hz of the 80-Hz Nyquist band
  EXPECT_LT(g, 1.3 * 24.0 / 80.0);

  // Rest 2:1 on C3, W = diag(1, -1): 3g at rest after -3g in the trial, so 3g - 6g e^-s over
  // s in [2, 4] time constants, whose median is at s = 3 (within the noise's ~5 %). Outputs
  // from the first 2 s would pull it down, towards -3g.
  const RestLogits r =
      rest_logits(diagonal_model(1.0, -1.0), {noise_recording(2.0, 1.0, 2)}, kRest);
  EXPECT_NEAR(r.median, (3.0 - 6.0 * std::exp(-3.0)) * g, 0.15 * g);
  EXPECT_EQ(r.segments, 12u);
  // Each 4-s rest gives the outputs of its last 2 s: 256 per segment at 128 Hz, give or take
  // the grid's phase.
  EXPECT_NEAR(static_cast<double>(r.count), 12 * 256.0, 12.0);

  // Rest as loud as the trials on C4 and C3: -3g throughout.
  const RestLogits l =
      rest_logits(diagonal_model(1.0, -1.0), {noise_recording(1.0, 2.0, 3)}, kRest);
  EXPECT_NEAR(l.median, -3.0 * g, 0.15 * g);

  // Without rest annotations of the given texts: nothing, median 0.
  const RestLogits none =
      rest_logits(diagonal_model(1.0, -1.0), {noise_recording(2.0, 1.0, 2)}, {"rest"});
  EXPECT_EQ(none.count, 0u);
  EXPECT_EQ(none.median, 0.0);
}

TEST(RestCentring, TheTrainerShiftsTheBiasByTheRestMedianAndKeepsEverythingElse) {
  // C3 louder at rest: a left/right model reads rest as one side.
  const std::vector<eeg::Recording> runs{noise_recording(2.0, 1.0, 4),
                                         noise_recording(2.0, 1.0, 5)};
  TrialTrainerConfig tc;
  tc.method = "csp-lda";
  tc.epochs.channels = {"C3", "C4"};
  tc.cv_folds = 3;
  tc.centre_on_rest = false;
  const TrialTraining plain = train_trial_decoder(runs, tc);
  tc.centre_on_rest = true;
  const TrialTraining centred = train_trial_decoder(runs, tc);

  const RestLogits rest = rest_logits(plain.model, runs, tc.epochs.labels.rest_texts);
  ASSERT_GT(rest.count, 0u);
  EXPECT_DOUBLE_EQ(centred.model.b, plain.model.b - rest.median);
  EXPECT_DOUBLE_EQ(centred.model.training.rest_logit_median, rest.median);
  EXPECT_EQ(centred.model.training.rest_outputs, rest.count);
  EXPECT_EQ(plain.model.training.rest_outputs, 0u);
  // A bias does not change a ranking: the same CV, the same filters.
  EXPECT_DOUBLE_EQ(centred.calibration_cv.auc, plain.calibration_cv.auc);
  EXPECT_EQ(centred.model.csp_filters, plain.model.csp_filters);
  EXPECT_NE(centred.description.find("centred on rest"), std::string::npos) << centred.description;
  // After centring, the median at rest is 0 (the recursion is the same; the bias only adds).
  EXPECT_NEAR(rest_logits(centred.model, runs, tc.epochs.labels.rest_texts).median, 0.0, 1e-9);

  // The model file keeps the figures, and a file written before them still loads.
  const std::string text = to_yaml(centred.model);
  const DecoderModel back = model_from_yaml(text, "centred");
  EXPECT_EQ(back.training.rest_logit_median, centred.model.training.rest_logit_median);
  EXPECT_EQ(back.training.rest_outputs, centred.model.training.rest_outputs);
  std::string old = text;
  for (const char* key : {"rest_logit_median", "rest_outputs"}) {
    const auto at = old.find(key);
    ASSERT_NE(at, std::string::npos);
    old.erase(old.rfind('\n', at), old.find('\n', at) - old.rfind('\n', at));
  }
  EXPECT_EQ(model_from_yaml(old, "old").training.rest_outputs, 0u);
}

}  // namespace
}  // namespace mindstep::decoder
