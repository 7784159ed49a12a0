#include "decoder/symmetric_features.h"

#include <gtest/gtest.h>

#include <random>

namespace mindstep::decoder {
namespace {

Eigen::MatrixXd random_symmetric(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g;
  Eigen::MatrixXd a(n, n);
  for (int i = 0; i < a.size(); ++i) a.data()[i] = g(rng);
  return a + a.transpose();
}

TEST(SymmetricFeatures, InnerProductIsTraceAndNormIsFrobenius) {
  const Eigen::MatrixXd a = random_symmetric(7, 1), b = random_symmetric(7, 2);
  EXPECT_EQ(svec(a).size(), 28);
  EXPECT_NEAR(svec(a).dot(svec(b)), (a.transpose() * b).trace(), 1e-10);
  EXPECT_NEAR(svec(a).norm(), a.norm(), 1e-12);
}

TEST(SymmetricFeatures, RoundTripAndSizeCheck) {
  const Eigen::MatrixXd a = random_symmetric(5, 3);
  EXPECT_LT((from_svec(svec(a), 5) - a).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_THROW(from_svec(Eigen::VectorXd::Zero(14), 5), std::invalid_argument);
  EXPECT_THROW(svec(Eigen::MatrixXd::Zero(2, 3)), std::invalid_argument);
}

}  // namespace
}  // namespace mindstep::decoder
