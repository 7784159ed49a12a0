// SPD matrix functions, Riemannian mean and distance, tangent map and OAS shrinkage.
#include "decoder/spd_math.h"

#include <gtest/gtest.h>

#include <random>

namespace mindstep::decoder {
namespace {

Eigen::MatrixXd random_spd(int n, std::mt19937& rng) {
  std::normal_distribution<double> g;
  Eigen::MatrixXd a(n, 2 * n);
  for (int i = 0; i < a.size(); ++i) a.data()[i] = g(rng);
  return a * a.transpose() / (2.0 * n) + 0.1 * Eigen::MatrixXd::Identity(n, n);
}

TEST(SpdMath, LogAndExpInvert) {
  std::mt19937 rng(1);
  const Eigen::MatrixXd c = random_spd(6, rng);
  EXPECT_LT((spd_exp(spd_log(c)) - c).norm(), 1e-10);
  const Eigen::MatrixXd r = spd_sqrt(c);
  EXPECT_LT((r * r - c).norm(), 1e-10);
  EXPECT_LT((spd_inv_sqrt(c) * c * spd_inv_sqrt(c) - Eigen::MatrixXd::Identity(6, 6)).norm(), 1e-9);
}

TEST(SpdMath, DistanceIsAffineInvariantAndMatchesTangentNorm) {
  std::mt19937 rng(2);
  const Eigen::MatrixXd a = random_spd(5, rng), b = random_spd(5, rng), g = random_spd(5, rng);
  const double d = riemann_distance(a, b);
  EXPECT_NEAR(riemann_distance(g * a * g.transpose(), g * b * g.transpose()), d, 1e-8);
  EXPECT_NEAR(tangent_vector(spd_inv_sqrt(a), b).norm(), d, 1e-9);
  EXPECT_NEAR(riemann_distance(a, a), 0.0, 1e-9);
}

TEST(SpdMath, RiemannMeanOfTwoIsTheGeodesicMidpoint) {
  std::mt19937 rng(3);
  const Eigen::MatrixXd a = random_spd(4, rng), b = random_spd(4, rng);
  const Eigen::MatrixXd m = riemann_mean({a, b}, 1e-12, 200);
  EXPECT_NEAR(riemann_distance(a, m), riemann_distance(b, m), 1e-7);
  EXPECT_NEAR(riemann_distance(a, m), 0.5 * riemann_distance(a, b), 1e-7);
  // Commuting matrices: the geometric mean of the eigenvalues.
  const Eigen::MatrixXd d1 = Eigen::Vector3d(1, 4, 9).asDiagonal();
  const Eigen::MatrixXd d2 = Eigen::Vector3d(4, 1, 1).asDiagonal();
  const Eigen::MatrixXd dm = riemann_mean({d1, d2}, 1e-12, 200);
  EXPECT_NEAR(dm(0, 0), 2.0, 1e-8);
  EXPECT_NEAR(dm(1, 1), 2.0, 1e-8);
  EXPECT_NEAR(dm(2, 2), 3.0, 1e-8);
}

TEST(SpdMath, OasShrinksTowardsScaledIdentityKeepingTheTrace) {
  std::mt19937 rng(4);
  const Eigen::MatrixXd s = random_spd(8, rng);
  const Eigen::MatrixXd few = oas_shrinkage(s, 3.0);
  const Eigen::MatrixXd many = oas_shrinkage(s, 1e6);
  EXPECT_NEAR(few.trace(), s.trace(), 1e-9);
  EXPECT_LT((many - s).norm(), 1e-3 * s.norm());  // plenty of samples: barely shrunk
  const Eigen::MatrixXd target = s.trace() / 8.0 * Eigen::MatrixXd::Identity(8, 8);
  EXPECT_LT((few - target).norm(), (s - target).norm());
}

}  // namespace
}  // namespace mindstep::decoder
