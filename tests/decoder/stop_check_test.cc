#include "decoder/stop_check.h"

#include <gtest/gtest.h>

#include <random>

#include "decoder/preprocessor.h"
#include "decoder/symmetric_features.h"
#include "decoder/trainer.h"
#include "eeg/montage.h"

namespace mindstep::decoder {
namespace {

// A stop request that arrives at the k-th poll; counts the polls.
int polls = 0;
int stop_at = 0;
bool stop_at_kth_poll() { return ++polls >= stop_at; }
bool never() {
  ++polls;
  return false;
}

eeg::Recording noise_recording(Eigen::Index samples, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0.0, 10.0);
  eeg::Recording rec;
  rec.source = "noise.edf";
  rec.sample_rate_hz = 160;
  rec.labels = {"C3", "C4", "Cz"};
  rec.units.assign(3, "uV");
  rec.samples.resize(samples, 3);
  for (Eigen::Index i = 0; i < rec.samples.size(); ++i) rec.samples.data()[i] = g(rng);
  return rec;
}

TEST(StopCheck, PreprocessingPollsEvery4096SamplesAndStopsAtTheRequest) {
  const eeg::Recording rec = noise_recording(20000, 1);
  const std::vector<std::string> channels{"C3", "C4", "Cz"};
  PreprocessingConfig config;
  config.spatial.laplacian = false;
  polls = 0;
  const PreprocessedSignal full = preprocess_recording(config, channels, rec, {&never});
  EXPECT_EQ(polls, 5);  // at samples 0, 4096, 8192, 12288, 16384
  // Polling changes nothing: the same x as without a stop check, bit for bit.
  const PreprocessedSignal plain = preprocess_recording(config, channels, rec);
  ASSERT_EQ(full.x.rows(), plain.x.rows());
  EXPECT_TRUE((full.x.array() == plain.x.array()).all());

  polls = 0;
  stop_at = 3;
  try {
    (void)preprocess_recording(config, channels, rec, {&stop_at_kth_poll});
    FAIL() << "no StopRequested";
  } catch (const StopRequested& e) {
    EXPECT_STREQ(e.what(), "stopped on request while preprocessing recording 'noise.edf'");
  }
  EXPECT_EQ(polls, 3);
}

TEST(StopCheck, SolverStopsAtTheRequestedIteration) {
  // Two channels, classes differing in channel 0's variance: an unbounded solve (tolerances 0)
  // would run all 100000 iterations.
  std::mt19937 rng(7);
  std::normal_distribution<double> g;
  const int m = 200;
  Eigen::MatrixXd f(m, static_cast<Eigen::Index>(svec_size(2)));
  Eigen::VectorXd labels(m), weights = Eigen::VectorXd::Ones(m);
  for (int t = 0; t < m; ++t) {
    labels(t) = t % 2 == 0 ? 1.0 : -1.0;
    Eigen::Matrix2d c = Eigen::Matrix2d::Identity();
    c(0, 0) += labels(t) > 0 ? 1.0 : 0.0;
    c(0, 1) = c(1, 0) = 0.1 * g(rng);
    Eigen::VectorXd row(svec_size(2));
    svec_lower(c, row.data());
    f.row(t) = row.transpose();
  }
  SolverConfig sc;
  sc.max_iterations = 100000;
  sc.tolerance = 0;
  sc.optimality_tolerance = 0;
  polls = 0;
  stop_at = 30 + 50;  // 30 polls in the step-size estimate, then 50 iterations
  try {
    (void)solve_spectral_logistic(f, labels, weights, 2, 0.1, 1.0, sc, {&stop_at_kth_poll});
    FAIL() << "no StopRequested";
  } catch (const StopRequested& e) {
    EXPECT_STREQ(e.what(), "stopped on request while solving eq. 4");
  }
  EXPECT_EQ(polls, 80);

  // A check that never stops leaves the result bit-identical to the solve without one.
  sc.max_iterations = 200;
  const SolverResult a = solve_spectral_logistic(f, labels, weights, 2, 0.1, 1.0, sc, {&never});
  const SolverResult b = solve_spectral_logistic(f, labels, weights, 2, 0.1, 1.0, sc);
  EXPECT_TRUE((a.w.array() == b.w.array()).all());
  EXPECT_EQ(a.b, b.b);
  EXPECT_EQ(a.iterations, b.iterations);
}

}  // namespace
}  // namespace mindstep::decoder
