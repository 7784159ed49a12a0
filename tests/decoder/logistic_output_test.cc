#include "decoder/logistic_output.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace mindstep::decoder {
namespace {

TEST(LogisticOutput, ProbabilitiesMatchEquationsOneAndTwo) {
  for (const double a : {-30.0, -3.0, -0.5, 0.0, 0.2, 4.0, 25.0}) {
    EXPECT_NEAR(probability_plus(a), 1.0 / (1.0 + std::exp(-a)), 1e-15);
    EXPECT_NEAR(probability_minus(a), std::exp(-a) / (1.0 + std::exp(-a)), 1e-15);
    EXPECT_NEAR(probability_plus(a) + probability_minus(a), 1.0, 1e-15);
  }
}

TEST(LogisticOutput, NoOverflowForHugeLogits) {
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(probability_plus(1000.0), 1.0);
  EXPECT_EQ(probability_plus(-1000.0), 0.0);
  EXPECT_EQ(probability_minus(1000.0), 0.0);
  EXPECT_EQ(probability_plus(inf), 1.0);
  EXPECT_EQ(probability_plus(-inf), 0.0);
  EXPECT_GT(probability_plus(-700.0), 0.0);  // no underflow to 0 through 1/(1+inf)
  EXPECT_NEAR(log1p_exp_neg(-1000.0), 1000.0, 1e-12);
  EXPECT_NEAR(log1p_exp_neg(1000.0), 0.0, 1e-300);
  EXPECT_NEAR(log1p_exp_neg(0.0), std::log(2.0), 1e-15);
}

TEST(LogisticOutput, LogitIsTraceFormula) {
  Eigen::MatrixXd w(2, 2), c(2, 2);
  w << 1, 2, 3, 4;
  c << 5, 6, 6, 8;
  EXPECT_DOUBLE_EQ(logit(w, 0.5, c), (w.transpose() * c).trace() + 0.5);
  EXPECT_THROW(logit(w, 0, Eigen::MatrixXd::Zero(3, 3)), std::invalid_argument);
}

}  // namespace
}  // namespace mindstep::decoder
