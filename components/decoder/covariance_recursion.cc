#include "decoder/covariance_recursion.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace mindstep::decoder {

CovarianceRecursion::CovarianceRecursion(std::size_t n, double window_n) : window_n_(window_n) {
  if (n == 0) throw std::invalid_argument("covariance recursion: n must be > 0");
  if (!(window_n >= 1) || !std::isfinite(window_n)) {
    throw std::invalid_argument("covariance recursion: window N must be >= 1, got " +
                                std::to_string(window_n));
  }
  const auto ni = static_cast<Eigen::Index>(n);
  c_ = Eigen::MatrixXd::Zero(ni, ni);
}

void CovarianceRecursion::update(const double* x) {
  const Eigen::Index n = c_.rows();
  // First step: C_1 = x_1^T x_1 (decay 0, weight 1).
  const double decay = steps_ == 0 ? 0.0 : (window_n_ - 1.0) / window_n_;
  const double weight = steps_ == 0 ? 1.0 : 1.0 / window_n_;
  double* data = c_.data();
  for (Eigen::Index j = 0; j < n; ++j) {
    const double wx = weight * x[j];
    double* col = data + j * n;
    for (Eigen::Index i = j; i < n; ++i) col[i] = decay * col[i] + wx * x[i];
  }
  ++steps_;
  upper_valid_ = false;
}

const Eigen::MatrixXd& CovarianceRecursion::covariance() const {
  if (!upper_valid_) {
    c_.template triangularView<Eigen::StrictlyUpper>() = c_.transpose();
    upper_valid_ = true;
  }
  return c_;
}

void CovarianceRecursion::reset() {
  c_.setZero();
  steps_ = 0;
  upper_valid_ = true;
}

}  // namespace mindstep::decoder
