#pragma once
// The online form of CSP + LDA: the eq. 6 recursion run on the spatially filtered signal
// y_t = F x_t keeps diag(F C_t F^T) in O(k n) per step (k filters), and the LDA reads the log of
// those variances: a_t = w . log(v_t) + b. It is the same function of C_t that CspLda::score
// computes offline, so the two agree for the same covariance.

#include <Eigen/Core>

namespace mindstep::decoder {

class FilteredLogVariance {
 public:
  /// filters: k x n; weights: k; window_n: N of eq. 6. Throws std::invalid_argument on sizes or
  /// window_n < 1. k = 0 gives a scorer that always returns b (unused slot of OnlineDecoder).
  FilteredLogVariance(const Eigen::MatrixXd& filters, const Eigen::VectorXd& weights, double b,
                      double window_n);

  /// Advances with x_t (n values) and returns a_t. Called at 128 Hz; no allocation.
  double update(const double* x);
  void reset();
  double value() const { return value_; }

 private:
  Eigen::MatrixXd f_;
  Eigen::VectorXd w_, v_, y_;
  double b_, window_n_, value_;
  bool first_ = true;
};

}  // namespace mindstep::decoder
