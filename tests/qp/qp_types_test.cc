#include "qp/qp_types.h"

#include <gtest/gtest.h>

#include <string>

namespace mindstep::qp {
namespace {

TEST(QpTypes, StatusNames) {
  EXPECT_EQ(to_string(QpStatus::kOptimal), "optimal");
  EXPECT_EQ(to_string(QpStatus::kInfeasible), "infeasible");
  EXPECT_EQ(to_string(QpStatus::kMaxIterations), "max-iterations");
  EXPECT_EQ(to_string(QpStatus::kNotPositiveDefinite), "not-positive-definite");
  EXPECT_EQ(to_string(QpStatus::kInvalidInput), "invalid-input");
}

TEST(QpTypes, MessageFormatsAndTruncates) {
  QpMessage m;
  EXPECT_TRUE(m.view().empty());
  m.format("H is %dx%d, expected %dx%d", 3, 4, 5, 5);
  EXPECT_EQ(m.view(), "H is 3x4, expected 5x5");
  const std::string long_text(1000, 'x');
  m.format("%s", long_text.c_str());
  EXPECT_EQ(m.view().size(), QpMessage::kCapacity - 1);
  m.clear();
  EXPECT_TRUE(m.view().empty());
}

TEST(QpTypes, AbsentBlocksAreEmpty) {
  EXPECT_EQ(no_matrix().size(), 0);
  EXPECT_EQ(no_vector().size(), 0);
  const Eigen::MatrixXd H = Eigen::MatrixXd::Identity(2, 2);
  const Eigen::VectorXd g = Eigen::VectorXd::Ones(2);
  const QpProblem p{.H = H, .g = g};
  EXPECT_EQ(p.A_eq.rows(), 0);
  EXPECT_EQ(p.C.rows(), 0);
  EXPECT_EQ(p.x_lower.size(), 0);
  EXPECT_EQ(p.H.data(), H.data());  // a view, not a copy
}

TEST(QpTypes, ConstraintRefEquality) {
  const ConstraintRef a{ConstraintKind::kInequality, 3, ConstraintSide::kUpper};
  EXPECT_EQ(a, (ConstraintRef{ConstraintKind::kInequality, 3, ConstraintSide::kUpper}));
  EXPECT_NE(a, (ConstraintRef{ConstraintKind::kInequality, 3, ConstraintSide::kLower}));
  EXPECT_EQ(ConstraintRef{}.kind, ConstraintKind::kNone);
}

}  // namespace
}  // namespace mindstep::qp
