#include "qp/dense_kernels.h"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <random>

namespace mindstep::qp {
namespace {

// Odd sizes and a column stride larger than the row count exercise the vector remainders and the
// lda handling of whichever variant (AVX2/FMA or baseline) the CPU selected.
Eigen::MatrixXd random_matrix(std::mt19937& rng, int rows, int cols) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::MatrixXd m(rows, cols);
  for (int j = 0; j < cols; ++j) {
    for (int i = 0; i < rows; ++i) m(i, j) = u(rng);
  }
  return m;
}

TEST(DenseKernels, MatchEigenOnStridedBlocks) {
  std::mt19937 rng(31);
  for (const int rows : {1, 3, 8, 13, 60, 81}) {
    for (const int cols : {1, 2, 7, 36, 61}) {
      const Eigen::MatrixXd storage = random_matrix(rng, rows + 5, cols);
      const auto A = storage.topRows(rows);
      const int lda = rows + 5;
      const Eigen::VectorXd x_rows = random_matrix(rng, rows, 1);
      const Eigen::VectorXd x_cols = random_matrix(rng, cols, 1);

      Eigen::VectorXd y(cols);
      kernels::gemv_t(rows, cols, storage.data(), lda, x_rows.data(), y.data());
      EXPECT_LE((y - A.transpose() * x_rows).lpNorm<Eigen::Infinity>(), 1e-13)
          << rows << "x" << cols;

      Eigen::VectorXd z = Eigen::VectorXd::Constant(rows, 7.0);  // must be overwritten
      kernels::gemv_n(rows, cols, storage.data(), lda, x_cols.data(), z.data());
      EXPECT_LE((z - A * x_cols).lpNorm<Eigen::Infinity>(), 1e-13) << rows << "x" << cols;

      Eigen::MatrixXd updated = storage;
      kernels::rank1_update(rows, cols, updated.data(), lda, x_rows.data(), x_cols.data());
      const Eigen::MatrixXd expected = A - x_rows * x_cols.transpose();
      EXPECT_LE((updated.topRows(rows) - expected).lpNorm<Eigen::Infinity>(), 1e-14);
      EXPECT_EQ(updated.bottomRows(5), storage.bottomRows(5));  // padding untouched
    }
  }
}

TEST(DenseKernels, RotationIsOrthogonal) {
  std::mt19937 rng(32);
  const Eigen::MatrixXd ab = random_matrix(rng, 37, 2);
  Eigen::MatrixXd rotated = ab;
  const double angle = 0.7;
  kernels::rotate(37, rotated.col(0).data(), rotated.col(1).data(), std::cos(angle),
                  std::sin(angle));
  Eigen::Matrix2d G;
  G << std::cos(angle), -std::sin(angle), std::sin(angle), std::cos(angle);
  EXPECT_LE((rotated - ab * G).lpNorm<Eigen::Infinity>(), 1e-15);
  EXPECT_NEAR(rotated.squaredNorm(), ab.squaredNorm(), 1e-12);
}

}  // namespace
}  // namespace mindstep::qp
