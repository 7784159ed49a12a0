// The trial-covariance decoders on synthetic two-class covariances whose classes differ in the
// power of one source (an event-related desynchronisation), under per-trial power drift that
// dominates the raw entries: every decoder must separate the classes of held-out trials, the
// selection must keep one of the good candidates, and fits must be deterministic.
#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "decoder/csp_lda.h"
#include "decoder/decoder_registry.h"
#include "decoder/l2_logistic.h"
#include "decoder/mdm.h"
#include "decoder/model_selection.h"
#include "decoder/spectral_lr.h"
#include "decoder/tangent_space_lr.h"

namespace mindstep::decoder {
namespace {

// n channels mixing n sources; source 0 has variance 1.6 for class +1 and 1 for class -1 (and
// source 1 the other way round); source 2 is a strong nuisance (variance 30, like alpha or eye
// movements) whose power drifts from trial to trial by a log-normal factor of sd `drift`.
TrialCovariances synthetic_trials(int n, int trials, double drift, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g;
  Eigen::MatrixXd mix(n, n);
  for (int i = 0; i < mix.size(); ++i) mix.data()[i] = g(rng);
  TrialCovariances t;
  t.n_samples = 200;
  for (int k = 0; k < trials; ++k) {
    const int label = k % 2 == 0 ? 1 : -1;
    Eigen::VectorXd power = Eigen::VectorXd::Ones(n);
    power(label > 0 ? 0 : 1) = 1.6;
    power(2) = 30.0 * std::exp(drift * g(rng));
    Eigen::MatrixXd x(n, 200);
    for (int i = 0; i < x.size(); ++i) x.data()[i] = g(rng);
    const Eigen::MatrixXd s = mix * power.cwiseSqrt().asDiagonal() * x;
    t.covs.push_back(s * s.transpose() / 200.0);
    t.labels.push_back(label);
  }
  return t;
}

double cv_auc(const TrialClassifier& c, const TrialCovariances& t) {
  return cross_validate_trials(c, t, 5, 3).auc;
}

TEST(L2Logistic, MatchesTheOptimalityConditions) {
  std::mt19937 rng(5);
  std::normal_distribution<double> g;
  Eigen::MatrixXd x(30, 100);
  for (int i = 0; i < x.size(); ++i) x.data()[i] = g(rng);
  Eigen::VectorXd y(30);
  for (int i = 0; i < 30; ++i) y(i) = x(i, 0) + 0.5 * g(rng) > 0 ? 1 : -1;
  const LinearScore s = fit_l2_logistic(x, y, 1.0);
  // Stationarity of 1/2|w|^2 + C sum loss: w = C sum y_i sigma(-y_i z_i) x_i, sum of the same
  // terms without x_i = 0 (the unpenalised bias).
  Eigen::VectorXd grad_w = s.w;
  double grad_b = 0;
  for (int i = 0; i < 30; ++i) {
    const double z = y(i) * s(x.row(i).transpose());
    const double r = y(i) / (1.0 + std::exp(z));
    grad_w -= r * x.row(i).transpose();
    grad_b -= r;
  }
  EXPECT_LT(grad_w.norm(), 1e-6);
  EXPECT_LT(std::abs(grad_b), 1e-6);
}

TEST(TrialClassifiers, SeparateHeldOutTrialsUnderPowerDrift) {
  const auto t = synthetic_trials(8, 60, 0.8, 11);
  // The literal and trace-normalised features are defeated by the drift (next test); MDM's
  // distances include the nuisance direction, so it only stays above chance.
  for (const auto* name : {"paper-whitened", "paper-tangent", "ts-lr", "csp-lda", "selected"}) {
    EXPECT_GT(cv_auc(*make_trial_classifier(name), t), 0.85) << name;
  }
  EXPECT_GT(cv_auc(*make_trial_classifier("mdm"), t), 0.6);
}

TEST(TrialClassifiers, TheLiteralFeaturesAreDefeatedByPowerDriftAndNormalisationFixesIt) {
  // The diagnosis of issue 19 in miniature: the raw covariance entries are dominated by a
  // nuisance source whose power drifts and carries no class information; whitening by the mean
  // calibration covariance puts every direction on the same footing.
  const auto t = synthetic_trials(8, 60, 1.0, 12);
  const double literal = cv_auc(*make_trial_classifier("paper-literal"), t);
  const double trace = cv_auc(*make_trial_classifier("paper-trace"), t);
  const double whitened = cv_auc(*make_trial_classifier("paper-whitened"), t);
  std::printf("literal %.3f, trace %.3f, whitened %.3f\n", literal, trace, whitened);
  EXPECT_GT(whitened, literal + 0.1);
  EXPECT_GT(whitened, 0.85);
}

TEST(TrialClassifiers, ScoreSignFollowsTheLabels) {
  const auto t = synthetic_trials(6, 40, 0.2, 13);
  for (const auto& name : {"ts-lr", "csp-lda", "mdm", "paper-whitened"}) {
    auto c = make_trial_classifier(name);
    c->fit(t);
    int correct = 0;
    for (std::size_t i = 0; i < t.size(); ++i) {
      correct += (c->score(t.covs[i]) > 0) == (t.labels[i] > 0) ? 1 : 0;
    }
    EXPECT_GT(correct, 32) << name;  // 40 training trials: far above chance, never inverted
  }
}

TEST(TrialClassifiers, WhitenedModelIsLinearInTheRawCovariance) {
  const auto t = synthetic_trials(6, 40, 0.5, 14);
  SpectralLrConfig cfg;
  cfg.features = SpectralFeatures::kWhitened;
  SpectralLr c(cfg);
  c.fit(t);
  const Eigen::MatrixXd w = c.raw_weights();
  for (std::size_t i = 0; i < 5; ++i) {
    EXPECT_NEAR((w.array() * t.covs[i].array()).sum() + c.bias(), c.score(t.covs[i]), 1e-9);
  }
}

TEST(ModelSelection, KeepsTheBestCandidateAndIsDeterministic) {
  const auto t = synthetic_trials(8, 50, 1.5, 15);
  SelectedClassifier a(selection_candidates()), b(selection_candidates());
  a.fit(t);
  b.fit(t);
  EXPECT_EQ(a.chosen().name(), b.chosen().name());
  EXPECT_EQ(a.score(t.covs[0]), b.score(t.covs[0]));
  double best = 0;
  for (const auto& f : a.candidate_figures()) best = std::max(best, f.auc);
  EXPECT_EQ(a.chosen_figures().auc, best);
  EXPECT_GT(best, 0.85);
}

TEST(TrialClassifiers, RejectSingleClassAndUnknownNames) {
  auto t = synthetic_trials(4, 10, 0.1, 16);
  for (auto& l : t.labels) l = 1;
  for (const auto& name : decoder_names()) {
    EXPECT_THROW(make_trial_classifier(name)->fit(t), std::invalid_argument) << name;
  }
  EXPECT_THROW(make_trial_classifier("lda"), std::invalid_argument);
}

}  // namespace
}  // namespace mindstep::decoder
