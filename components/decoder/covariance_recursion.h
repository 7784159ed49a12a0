#pragma once
// Recursive covariance of the preprocessed EEG, paper eq. 6:
//   C_1 = x_1^T x_1,   C_t = x_t^T x_t / N + (N - 1) / N C_{t-1}.

#include <Eigen/Core>
#include <cstddef>

namespace mindstep::decoder {

class CovarianceRecursion {
 public:
  /// n channels; window_n = N of eq. 6 (steps, >= 1; time constant N / 128 s at 128 Hz).
  /// Throws std::invalid_argument otherwise.
  CovarianceRecursion(std::size_t n, double window_n);

  /// One step of eq. 6 with the row x_t (n values, spatially filtered, uV). Rank-1 update of the
  /// lower triangle; called at 128 Hz, no allocation.
  void update(const double* x);

  /// C_t, symmetric n x n (uV^2). Fills the upper triangle on demand (O(n^2), not for the loop).
  const Eigen::MatrixXd& covariance() const;

  /// Lower triangle of C_t (the upper one is stale); for allocation-free readers.
  const Eigen::MatrixXd& lower() const { return c_; }

  void reset();
  std::size_t steps() const { return steps_; }
  double window_n() const { return window_n_; }
  std::size_t size() const { return static_cast<std::size_t>(c_.rows()); }

 private:
  double window_n_;
  std::size_t steps_ = 0;
  mutable Eigen::MatrixXd c_;
  mutable bool upper_valid_ = true;
};

}  // namespace mindstep::decoder
