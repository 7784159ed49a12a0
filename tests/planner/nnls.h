#pragma once
// Lawson–Hanson nonnegative least squares, written independently of the planner so the tests can
// re-solve static equilibrium on their own.

#include <Eigen/Dense>
#include <limits>
#include <vector>

namespace mindstep::planner::test {

/// argmin |A x - b| subject to x >= 0.
inline Eigen::VectorXd nnls(const Eigen::MatrixXd& a, const Eigen::VectorXd& b,
                            int max_iterations = 500) {
  const Eigen::Index n = a.cols();
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
  std::vector<bool> passive(static_cast<std::size_t>(n), false);
  const double tol = 1e-12 * (1.0 + a.norm() * b.norm());
  for (int it = 0; it < max_iterations; ++it) {
    const Eigen::VectorXd grad = a.transpose() * (b - a * x);
    Eigen::Index best = -1;
    double best_value = tol;
    for (Eigen::Index j = 0; j < n; ++j) {
      if (!passive[static_cast<std::size_t>(j)] && grad[j] > best_value) {
        best_value = grad[j];
        best = j;
      }
    }
    if (best < 0) {
      break;
    }
    passive[static_cast<std::size_t>(best)] = true;
    for (int inner = 0; inner < max_iterations; ++inner) {
      std::vector<Eigen::Index> idx;
      for (Eigen::Index j = 0; j < n; ++j) {
        if (passive[static_cast<std::size_t>(j)]) {
          idx.push_back(j);
        }
      }
      Eigen::MatrixXd ap(a.rows(), static_cast<Eigen::Index>(idx.size()));
      for (std::size_t k = 0; k < idx.size(); ++k) {
        ap.col(static_cast<Eigen::Index>(k)) = a.col(idx[k]);
      }
      const Eigen::VectorXd zp = ap.completeOrthogonalDecomposition().solve(b);
      bool all_positive = true;
      for (Eigen::Index k = 0; k < zp.size(); ++k) {
        all_positive = all_positive && zp[k] > 0.0;
      }
      if (all_positive) {
        x.setZero();
        for (std::size_t k = 0; k < idx.size(); ++k) {
          x[idx[k]] = zp[static_cast<Eigen::Index>(k)];
        }
        break;
      }
      double alpha = std::numeric_limits<double>::infinity();
      for (std::size_t k = 0; k < idx.size(); ++k) {
        const double z = zp[static_cast<Eigen::Index>(k)];
        if (z <= 0.0) {
          alpha = std::min(alpha, x[idx[k]] / (x[idx[k]] - z));
        }
      }
      for (std::size_t k = 0; k < idx.size(); ++k) {
        x[idx[k]] += alpha * (zp[static_cast<Eigen::Index>(k)] - x[idx[k]]);
        if (x[idx[k]] <= 1e-14) {
          x[idx[k]] = 0.0;
          passive[static_cast<std::size_t>(idx[k])] = false;
        }
      }
    }
  }
  return x;
}

}  // namespace mindstep::planner::test
