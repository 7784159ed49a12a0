#include "decoder/covariance_recursion.h"

#include <gtest/gtest.h>

#include <random>

#include "decoder/logistic_output.h"

namespace mindstep::decoder {
namespace {

Eigen::MatrixXd random_signal(int steps, int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0, 5);
  Eigen::MatrixXd x(steps, n);
  for (int i = 0; i < x.size(); ++i) x.data()[i] = g(rng);
  return x;
}

// Direct formula of eq. 6 unrolled: C_t = sum_s w_s x_s^T x_s with w = (1/N)((N-1)/N)^(t-s) for
// s > 1 and ((N-1)/N)^(t-1) for s = 1.
Eigen::MatrixXd direct(const Eigen::MatrixXd& x, int t, double n) {
  const double d = (n - 1) / n;
  Eigen::MatrixXd c = std::pow(d, t - 1) * x.row(0).transpose() * x.row(0);
  for (int s = 1; s < t; ++s) c += std::pow(d, t - 1 - s) / n * x.row(s).transpose() * x.row(s);
  return c;
}

TEST(CovarianceRecursion, MatchesDirectFormula) {
  const Eigen::MatrixXd x = random_signal(300, 8, 1);
  for (const double n : {1.0, 16.0, 128.0}) {
    CovarianceRecursion rec(8, n);
    for (int t = 1; t <= 300; ++t) {
      const Eigen::VectorXd row = x.row(t - 1).transpose();
      rec.update(row.data());
      if (t == 1 || t == 2 || t == 77 || t == 300) {
        const Eigen::MatrixXd c = direct(x, t, n);
        EXPECT_LT((rec.covariance() - c).cwiseAbs().maxCoeff(), 1e-10 * c.cwiseAbs().maxCoeff())
            << "N=" << n << " t=" << t;
      }
    }
  }
}

TEST(CovarianceRecursion, FirstStepIsOuterProductAndResetRestarts) {
  CovarianceRecursion rec(2, 128);
  const double x[2] = {3, -2};
  rec.update(x);
  EXPECT_DOUBLE_EQ(rec.covariance()(0, 0), 9);
  EXPECT_DOUBLE_EQ(rec.covariance()(0, 1), -6);
  EXPECT_DOUBLE_EQ(rec.covariance()(1, 0), -6);
  rec.reset();
  rec.update(x);
  EXPECT_DOUBLE_EQ(rec.covariance()(1, 1), 4);
  EXPECT_THROW(CovarianceRecursion(2, 0.5), std::invalid_argument);
}

// The O(n r) logit recursion equals tr(W^T C_t) + b with C_t from eq. 6, also for W non-symmetric
// and of low rank.
TEST(IncrementalLogit, MatchesDirectTraceFormula) {
  const int n = 12;
  const Eigen::MatrixXd x = random_signal(500, n, 2);
  std::mt19937 rng(4);
  std::normal_distribution<double> g(0, 1);
  Eigen::MatrixXd u(n, 2);
  for (int i = 0; i < u.size(); ++i) u.data()[i] = g(rng);
  Eigen::MatrixXd w_lowrank = u * u.transpose();
  w_lowrank(0, 1) += 0.3;  // non-symmetric part must not matter
  Eigen::MatrixXd w_full(n, n);
  for (int i = 0; i < w_full.size(); ++i) w_full.data()[i] = g(rng);
  for (const auto* w : {&w_lowrank, &w_full}) {
    IncrementalLogit inc(*w, -0.7, 64);
    CovarianceRecursion rec(n, 64);
    for (int t = 0; t < 500; ++t) {
      const Eigen::VectorXd row = x.row(t).transpose();
      rec.update(row.data());
      const double a = inc.update(row.data());
      const double a_direct = logit(*w, -0.7, rec.covariance());
      ASSERT_NEAR(a, a_direct, 1e-9 * (1 + std::abs(a_direct))) << "t=" << t;
    }
  }
  // Rank 2 plus the symmetric part of the (0,1) perturbation (rank 2): at most 4 of 12.
  EXPECT_LE(IncrementalLogit(w_lowrank, 0, 64).rank(), 4u);
}

}  // namespace
}  // namespace mindstep::decoder
