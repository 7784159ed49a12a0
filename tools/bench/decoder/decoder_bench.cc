// Decoder timing against the paper's table (§6, Xeon E5-2687W): BCI signal buffering 0.137 ms per
// 2048-Hz sample, classification 0.204 ms at 128 Hz (6.20 ms when a command is sent), classifier
// training ~30 min.
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "decoder/covariance_recursion.h"
#include "decoder/hysteresis.h"
#include "decoder/logistic_output.h"
#include "decoder/preprocessor.h"
#include "decoder/trainer.h"
#include "eeg/montage.h"
#include "eeg/synthetic_eeg.h"

namespace mindstep::decoder {
namespace {

Eigen::MatrixXd noise(Eigen::Index rows, Eigen::Index cols, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0, 10);
  Eigen::MatrixXd x(rows, cols);
  for (Eigen::Index i = 0; i < x.size(); ++i) x.data()[i] = g(rng);
  return x;
}

// Band-pass + resampling + spatial filter, per 2048-Hz input sample, 64 channels.
void BM_PreprocessingPer2048HzSample(benchmark::State& state) {
  const auto& labels = eeg::physionet64_labels();
  Preprocessor pre(PreprocessingConfig{}, labels, labels, 2048.0);
  const Eigen::MatrixXd chunk = noise(2048, 64, 1);
  std::vector<double> out(64 * static_cast<std::size_t>(pre.max_outputs_per_input()));
  Eigen::Index row = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(pre.push(chunk, row, out.data()));
    row = row + 1 == chunk.rows() ? 0 : row + 1;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_PreprocessingPer2048HzSample);

// One 128-Hz classification step: eq. 6 update, logit (eq. 3, incremental), eq. 1-2, eq. 7.
// Arg 0: evidence hovering near 0.5 (no command); arg 1: confident, a command every other step.
void BM_ClassificationStep(benchmark::State& state) {
  const int n = 64;
  std::mt19937 rng(2);
  std::normal_distribution<double> g;
  Eigen::MatrixXd u(n, 6);
  for (Eigen::Index i = 0; i < u.size(); ++i) u.data()[i] = g(rng);
  const bool commands_sent = state.range(0) == 1;
  // No command: |a| stays tiny so p ~ 0.5. Commands: b = 50 so p ~ 1 and eq. 7 fires +1, 0, +1...
  const Eigen::MatrixXd w = u * u.transpose() * 1e-7;
  const double b = commands_sent ? 50.0 : 0.0;
  // Row-major: each x_t contiguous, as the preprocessor delivers it.
  const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> x =
      noise(1024, n, 3);
  CovarianceRecursion cov(n, 128);
  IncrementalLogit logit(w, b, 128);
  Hysteresis hyst;
  Eigen::Index row = 0;
  std::int64_t commands = 0;
  for (auto _ : state) {
    const double* xt = x.data() + row * n;
    cov.update(xt);
    const double a = logit.update(xt);
    const int c = hyst.update(probability_plus(a), probability_minus(a));
    commands += c != 0 ? 1 : 0;
    benchmark::DoNotOptimize(c);
    row = row + 1 == x.rows() ? 0 : row + 1;
  }
  state.counters["commands_per_step"] =
      benchmark::Counter(static_cast<double>(commands), benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_ClassificationStep)->Arg(0)->Arg(1);

// Training on 15 min (3 x 5 min) of 64-channel synthetic calibration at 2048 Hz: preprocessing,
// recursion, FISTA.
void BM_Training15Minutes(benchmark::State& state) {
  eeg::SyntheticEeg gen(eeg::SyntheticEegConfig{});
  std::vector<eeg::Recording> sessions;
  std::mt19937 rng(4);
  for (int s = 0; s < 3; ++s) {
    eeg::Recording rec;
    rec.source = "synthetic";
    rec.sample_rate_hz = 2048;
    rec.labels = gen.montage().labels();
    rec.units.assign(64, "uV");
    rec.samples.resize(2048 * 300, 64);
    Eigen::Index row = 0;
    for (int t = 0; t < 50; ++t) {  // 50 x (2 s rest + 4 s cue) = 5 min
      gen.set_intent(eeg::Intent::Rest);
      gen.generate(rec.samples.middleRows(row, 4096));
      row += 4096;
      const bool left = rng() % 2 == 0;
      rec.annotations.push_back({row / 2048.0, 4.0, left ? "left" : "right"});
      gen.set_intent(left ? eeg::Intent::Left : eeg::Intent::Right);
      gen.generate(rec.samples.middleRows(row, 8192));
      row += 8192;
    }
    sessions.push_back(std::move(rec));
  }
  TrainerConfig cfg;
  cfg.labels.plus_texts = {"left"};
  cfg.labels.minus_texts = {"right"};
  cfg.dataset.epoch_start_s = 1.0;
  cfg.dataset.epoch_length_s = 3.0;
  for (auto _ : state) {
    const DecoderModel m = train(sessions, cfg);
    state.counters["samples"] = static_cast<double>(m.training.n_samples);
    state.counters["iterations"] = static_cast<double>(m.training.iterations);
    state.counters["rank"] = static_cast<double>(m.training.rank);
    state.counters["train_acc"] = m.training.training_accuracy;
  }
}
BENCHMARK(BM_Training15Minutes)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace
}  // namespace mindstep::decoder

BENCHMARK_MAIN();
