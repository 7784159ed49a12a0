#pragma once
// Logistic output of the decoder, paper eq. 1-3:
//   a_t = tr(W^T C_t) + b,   P(k_t = +1 | C_t) = 1 / (1 + exp(-a_t)),   P(k_t = -1) = 1 - that.

#include <Eigen/Core>
#include <cstddef>

namespace mindstep::decoder {

/// a = tr(W^T C) + b (direct formula). Throws std::invalid_argument if the sizes differ.
double logit(const Eigen::MatrixXd& w, double b, const Eigen::MatrixXd& c);

/// P(k = +1) for logit a, eq. 1, without overflow for any finite or infinite a.
double probability_plus(double a);
/// P(k = -1) for logit a, eq. 2, computed directly (not as 1 - p, which loses precision).
double probability_minus(double a);
/// ln(1 + exp(-z)) without overflow (the loss of eq. 4 at margin z = k a).
double log1p_exp_neg(double z);

/// The logit of eq. 3 for the C_t of eq. 6 updated in O(n r) per step (r = rank of W) instead of
/// O(n^2): with the same recursion,
///   a_t - b = (1/N) x_t W x_t^T + (N-1)/N (a_{t-1} - b),   a_1 - b = x_1 W x_1^T,
/// and x W x^T = sum_i s_i (v_i^T x)^2 from the eigendecomposition of the symmetric part of W
/// (tr(W^T C) only sees that part because C is symmetric).
class IncrementalLogit {
 public:
  /// w: n x n weights (any; its symmetric part is used), in the units of C; window_n: N of eq. 6.
  /// Eigenvalues below 1e-12 of the largest are dropped. Throws std::invalid_argument if w is not
  /// square or window_n < 1.
  IncrementalLogit(const Eigen::MatrixXd& w, double b, double window_n);

  /// Advances with x_t (n values) and returns a_t. Called at 128 Hz; no allocation.
  double update(const double* x);

  void reset();
  double value() const { return quad_ + b_; }  ///< a_t of the last update (b before the first)
  std::size_t rank() const { return static_cast<std::size_t>(s_.size()); }
  std::size_t size() const { return static_cast<std::size_t>(v_.rows()); }

 private:
  double b_;
  double window_n_;
  Eigen::MatrixXd v_;  // n x r eigenvectors
  Eigen::VectorXd s_;  // r eigenvalues
  Eigen::VectorXd y_;  // workspace V^T x
  double quad_ = 0.0;  // a_t - b
  bool first_ = true;
};

}  // namespace mindstep::decoder
