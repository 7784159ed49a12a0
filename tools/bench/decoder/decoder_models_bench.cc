// Online cost of each selectable decoder (issue 19: <= 2 us per 2048-Hz sample, <= 10 us per
// 128-Hz classification step) and the training with per-user model selection on a 15-minute
// calibration (<= 60 s). The trial decoders without an online form (TS+LR, MDM, the tangent-space
// eq. 4) are timed scoring one covariance, to show why they are not run at 128 Hz.
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "decoder/covariance_recursion.h"
#include "decoder/decoder_registry.h"
#include "decoder/filtered_log_variance.h"
#include "decoder/hysteresis.h"
#include "decoder/logistic_output.h"
#include "decoder/preprocessor.h"
#include "decoder/trial_epochs.h"
#include "decoder/trial_trainer.h"
#include "eeg/montage.h"
#include "eeg/synthetic_eeg.h"

namespace mindstep::decoder {
namespace {

using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

RowMajor noise(Eigen::Index rows, Eigen::Index cols, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0, 10);
  RowMajor x(rows, cols);
  for (Eigen::Index i = 0; i < x.size(); ++i) x.data()[i] = g(rng);
  return x;
}

// The MOABB chain of the trial decoders (8-32 Hz, no spatial filter), per 2048-Hz sample.
void BM_MoabbPreprocessingPer2048HzSample(benchmark::State& state) {
  const auto& labels = eeg::physionet64_labels();
  Preprocessor pre(EpochConfig::moabb_preprocessing(), labels, labels, 2048.0);
  const Eigen::MatrixXd chunk = noise(2048, 64, 1);
  std::vector<double> out(64 * static_cast<std::size_t>(pre.max_outputs_per_input()));
  Eigen::Index row = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(pre.push(chunk, row, out.data()));
    row = row + 1 == chunk.rows() ? 0 : row + 1;
  }
}
BENCHMARK(BM_MoabbPreprocessingPer2048HzSample);

// One 128-Hz step of a whitened eq. 3 model (paper-whitened: W' = P^-1/2 W P^-1/2 has the rank
// of W; arg = that rank), with the eq. 6 recursion and eq. 7 as the online decoder runs them.
void BM_StepWhitenedLogit(benchmark::State& state) {
  const int n = 64;
  std::mt19937 rng(2);
  std::normal_distribution<double> g;
  Eigen::MatrixXd u(n, state.range(0));
  for (Eigen::Index i = 0; i < u.size(); ++i) u.data()[i] = g(rng);
  const RowMajor x = noise(1024, n, 3);
  CovarianceRecursion cov(n, 128);
  IncrementalLogit logit(u * u.transpose() * 1e-7, 0.0, 128);
  Hysteresis hyst;
  Eigen::Index row = 0;
  for (auto _ : state) {
    const double* xt = x.data() + row * n;
    cov.update(xt);
    const double a = logit.update(xt);
    benchmark::DoNotOptimize(hyst.update(probability_plus(a), probability_minus(a)));
    row = row + 1 == x.rows() ? 0 : row + 1;
  }
}
BENCHMARK(BM_StepWhitenedLogit)->Arg(8)->Arg(64);

// One 128-Hz step of a CSP + LDA model (8 filters of 64 channels).
void BM_StepCspLda(benchmark::State& state) {
  const int n = 64;
  const RowMajor x = noise(1024, n, 4);
  const Eigen::MatrixXd f = noise(8, n, 5) * 0.1;
  CovarianceRecursion cov(n, 128);
  FilteredLogVariance csp(f, Eigen::VectorXd::Constant(8, 0.1), 0.0, 128);
  Hysteresis hyst;
  Eigen::Index row = 0;
  for (auto _ : state) {
    const double* xt = x.data() + row * n;
    cov.update(xt);
    const double a = csp.update(xt);
    benchmark::DoNotOptimize(hyst.update(probability_plus(a), probability_minus(a)));
    row = row + 1 == x.rows() ? 0 : row + 1;
  }
}
BENCHMARK(BM_StepCspLda);

// Synthetic calibration: `minutes` of 64-channel EEG at 160 Hz in 5-min runs of 2 s rest + 4 s
// cue (left/right at random).
std::vector<eeg::Recording> calibration(int minutes) {
  eeg::SyntheticEegConfig cfg;
  cfg.sample_rate_hz = 160.0;  // eegmmidb's rate; 15 min at 2048 Hz would be 0.9 GB
  eeg::SyntheticEeg gen(cfg);
  std::vector<eeg::Recording> runs;
  std::mt19937 rng(6);
  const double fs = gen.config().sample_rate_hz;
  for (int s = 0; s < minutes / 5; ++s) {
    eeg::Recording rec;
    rec.source = "synthetic";
    rec.sample_rate_hz = fs;
    rec.labels = gen.montage().labels();
    rec.units.assign(64, "uV");
    const auto rest = static_cast<Eigen::Index>(2 * fs), cue = static_cast<Eigen::Index>(4 * fs);
    rec.samples.resize(50 * (rest + cue), 64);
    Eigen::Index row = 0;
    for (int t = 0; t < 50; ++t) {
      gen.set_intent(eeg::Intent::Rest);
      gen.generate(rec.samples.middleRows(row, rest));
      row += rest;
      const bool left = rng() % 2 == 0;
      rec.annotations.push_back({static_cast<double>(row) / fs, 4.0, left ? "T1" : "T2"});
      gen.set_intent(left ? eeg::Intent::Left : eeg::Intent::Right);
      gen.generate(rec.samples.middleRows(row, cue));
      row += cue;
    }
    runs.push_back(std::move(rec));
  }
  return runs;
}

// Scoring one 64 x 64 covariance with a fitted trial decoder (the offline-only ones included).
void BM_ScoreOneCovariance(benchmark::State& state, const char* name) {
  static const EpochSet set = epoch_covariances(calibration(5), EpochConfig{});
  auto c = make_trial_classifier(name);
  c->fit(set.trials);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(c->score(set.trials.covs[i]));
    i = (i + 1) % set.trials.size();
  }
}
BENCHMARK_CAPTURE(BM_ScoreOneCovariance, ts_lr, "ts-lr")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ScoreOneCovariance, mdm, "mdm")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ScoreOneCovariance, csp_lda, "csp-lda")->Unit(benchmark::kMicrosecond);

// Training with model selection (5-fold CV of each candidate, refit of the best) on 15 minutes.
void BM_TrainSelected15Minutes(benchmark::State& state, const char* method) {
  const auto runs = calibration(15);
  for (auto _ : state) {
    if (std::string(method) == "selected-online") {
      TrialTrainerConfig tc;
      tc.method = method;
      benchmark::DoNotOptimize(train_trial_decoder(runs, tc).model.b);
    } else {
      const EpochSet set = epoch_covariances(runs, EpochConfig{});
      auto c = make_trial_classifier(method);
      c->fit(set.trials);
      benchmark::DoNotOptimize(c->score(set.trials.covs[0]));
    }
  }
}
BENCHMARK_CAPTURE(BM_TrainSelected15Minutes, selected_online, "selected-online")
    ->Unit(benchmark::kSecond)
    ->Iterations(1);
BENCHMARK_CAPTURE(BM_TrainSelected15Minutes, selected, "selected")
    ->Unit(benchmark::kSecond)
    ->Iterations(1);

}  // namespace
}  // namespace mindstep::decoder

BENCHMARK_MAIN();
