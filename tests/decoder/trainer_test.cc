#include "decoder/trainer.h"

#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <random>

#include "decoder/logistic_output.h"
#include "decoder/symmetric_features.h"

namespace mindstep::decoder {
namespace {

// Samples C = (1/T) sum x x^T with class-dependent channel variances (class +1: channel 0 louder,
// class -1: channel 1 louder), like ERD on two electrodes; `gap` sets the separability.
struct Problem {
  std::vector<Eigen::MatrixXd> c;
  Eigen::MatrixXd features;
  Eigen::VectorXd labels, weights;
};

Problem make_problem(int n, int m, double gap, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g;
  Problem p;
  p.features.resize(m, static_cast<Eigen::Index>(svec_size(n)));
  p.labels.resize(m);
  p.weights = Eigen::VectorXd::Constant(m, 0.5);
  Eigen::MatrixXd mix = Eigen::MatrixXd::Identity(n, n);
  for (int i = 0; i < n; ++i) mix(i, (i + 1) % n) = 0.3;
  for (int t = 0; t < m; ++t) {
    const int k = t % 2 == 0 ? 1 : -1;
    Eigen::VectorXd sd = Eigen::VectorXd::Ones(n);
    sd(k > 0 ? 0 : 1) += gap;
    Eigen::MatrixXd c = Eigen::MatrixXd::Zero(n, n);
    for (int s = 0; s < 20; ++s) {
      Eigen::VectorXd x(n);
      for (int i = 0; i < n; ++i) x(i) = sd(i) * g(rng);
      x = mix * x;
      c += x * x.transpose() / 20.0;
    }
    p.c.push_back(c);
    p.features.row(t) = svec(c).transpose();
    p.labels(t) = k;
  }
  return p;
}

// Gradient of the smooth part, computed from the full matrices (independent of svec).
void gradient(const Problem& p, const Eigen::MatrixXd& w, double b, double scale,
              Eigen::MatrixXd& gw, double& gb) {
  gw = Eigen::MatrixXd::Zero(w.rows(), w.cols());
  gb = 0;
  for (std::size_t t = 0; t < p.c.size(); ++t) {
    const double a = (w.transpose() * p.c[t]).trace() / scale + b;
    const double k = p.labels(static_cast<Eigen::Index>(t));
    const double gt = -p.weights(static_cast<Eigen::Index>(t)) * k / (1.0 + std::exp(k * a));
    gw += gt * p.c[t] / scale;
    gb += gt;
  }
}

int rank_of(const Eigen::MatrixXd& w) {
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(w);
  const double top = svd.singularValues()(0);
  if (top == 0) return 0;
  int r = 0;
  for (Eigen::Index i = 0; i < svd.singularValues().size(); ++i) {
    r += svd.singularValues()(i) > 1e-7 * top ? 1 : 0;
  }
  return r;
}

TEST(Trainer, SolutionSatisfiesNuclearNormOptimalityCondition) {
  const int n = 6;
  const Problem p = make_problem(n, 300, 0.5, 11);
  const double scale = 2.0;
  SolverConfig cfg;
  cfg.tolerance = 1e-13;
  cfg.optimality_tolerance = 1e-7;  // the floor in double precision is about 3e-8
  cfg.max_iterations = 20000;
  for (const double lambda : {0.5, 2.0, 5.0}) {
    const SolverResult r =
        solve_spectral_logistic(p.features, p.labels, p.weights, n, lambda, scale, cfg);
    ASSERT_TRUE(r.converged) << "lambda=" << lambda << " iterations=" << r.iterations
                             << " objective=" << r.objective;
    Eigen::MatrixXd g;
    double gb;
    gradient(p, r.w, r.b, scale, g, gb);
    EXPECT_NEAR(gb, 0.0, 1e-5) << "lambda=" << lambda;
    // -G in lambda * d|W|_*: -G/lambda = U V^T + Z, U^T Z = 0, Z V = 0, |Z|_2 <= 1.
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(r.w, Eigen::ComputeFullU | Eigen::ComputeFullV);
    const int rank = rank_of(r.w);
    ASSERT_GT(rank, 0) << "lambda=" << lambda;
    ASSERT_LT(rank, n) << "lambda=" << lambda << " gives full rank: test not informative";
    const Eigen::MatrixXd u = svd.matrixU().leftCols(rank), v = svd.matrixV().leftCols(rank);
    const Eigen::MatrixXd z = -g / lambda - u * v.transpose();
    // Tolerances: the solver stops at a gradient-mapping residual ~1e-6 (gradients are O(10)).
    EXPECT_LT((u.transpose() * z).norm(), 1e-4) << "lambda=" << lambda;
    EXPECT_LT((z * v).norm(), 1e-4) << "lambda=" << lambda;
    EXPECT_GT((u * v.transpose()).norm(), 0.9);  // the condition is not trivially met
    Eigen::JacobiSVD<Eigen::MatrixXd> zsvd(z);
    EXPECT_LE(zsvd.singularValues()(0), 1.0 + 1e-4) << "lambda=" << lambda;
    // And the solution is symmetric.
    EXPECT_LT((r.w - r.w.transpose()).norm(), 1e-12);
  }
}

TEST(Trainer, ZeroLambdaSeparatesAndLargeLambdaGivesZeroW) {
  const int n = 4;
  const Problem p = make_problem(n, 80, 3.0, 5);
  SolverConfig cfg;
  cfg.max_iterations = 3000;
  const SolverResult free =
      solve_spectral_logistic(p.features, p.labels, p.weights, n, 0.0, 1.0, cfg);
  int correct = 0;
  for (Eigen::Index t = 0; t < p.labels.size(); ++t) {
    const double a = (free.w.transpose() * p.c[static_cast<std::size_t>(t)]).trace() + free.b;
    correct += (a > 0) == (p.labels(t) > 0) ? 1 : 0;
  }
  EXPECT_EQ(correct, p.labels.size());

  // lambda_max = |grad_W|_2 at W = 0 with the optimal b (balanced classes: b = 0).
  Eigen::MatrixXd g;
  double gb;
  gradient(p, Eigen::MatrixXd::Zero(n, n), 0.0, 1.0, g, gb);
  ASSERT_NEAR(gb, 0.0, 1e-12);
  const double lambda_max = Eigen::JacobiSVD<Eigen::MatrixXd>(g).singularValues()(0);
  const SolverResult zero =
      solve_spectral_logistic(p.features, p.labels, p.weights, n, 1.01 * lambda_max, 1.0, cfg);
  EXPECT_EQ(zero.w.norm(), 0.0);
  EXPECT_NEAR(zero.b, 0.0, 1e-9);
  const SolverResult some =
      solve_spectral_logistic(p.features, p.labels, p.weights, n, 0.9 * lambda_max, 1.0, cfg);
  EXPECT_GT(some.w.norm(), 0.0);
}

TEST(Trainer, RankDropsAsLambdaGrows) {
  const int n = 8;
  const Problem p = make_problem(n, 200, 0.4, 9);
  SolverConfig cfg;
  cfg.tolerance = 1e-9;
  cfg.max_iterations = 10000;
  std::vector<int> ranks;
  for (const double lambda : {0.01, 0.3, 1.0, 3.0, 6.0}) {
    ranks.push_back(
        rank_of(solve_spectral_logistic(p.features, p.labels, p.weights, n, lambda, 1.0, cfg).w));
  }
  for (std::size_t i = 1; i < ranks.size(); ++i) EXPECT_LE(ranks[i], ranks[i - 1]) << i;
  EXPECT_GT(ranks.front(), ranks.back());
  EXPECT_EQ(ranks.front(), n);
}

TEST(Trainer, RejectsBadInput) {
  const Problem p = make_problem(3, 10, 1.0, 1);
  EXPECT_THROW(solve_spectral_logistic(p.features, p.labels, p.weights, 4, 1, 1),
               std::invalid_argument);
  Eigen::VectorXd bad = p.labels;
  bad(0) = 0.5;
  EXPECT_THROW(solve_spectral_logistic(p.features, bad, p.weights, 3, 1, 1), std::invalid_argument);
  EXPECT_THROW(solve_spectral_logistic(p.features, p.labels, p.weights, 3, -1, 1),
               std::invalid_argument);
  TrainerConfig tc;
  tc.lambda = -2;
  EXPECT_THROW(validate(tc), std::invalid_argument);
}

TEST(Trainer, FeatureScaleIsMeanChannelVariance) {
  Eigen::MatrixXd c1 = Eigen::MatrixXd::Identity(3, 3) * 4, c2 = Eigen::MatrixXd::Identity(3, 3);
  c2(0, 1) = c2(1, 0) = 7;  // off-diagonal entries do not count
  Eigen::MatrixXd rows(2, 6);
  rows.row(0) = svec(c1).transpose();
  rows.row(1) = svec(c2).transpose();
  EXPECT_DOUBLE_EQ(feature_scale_of(rows, 3), 2.5);
}

}  // namespace
}  // namespace mindstep::decoder
