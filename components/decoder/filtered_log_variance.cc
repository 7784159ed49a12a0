#include "decoder/filtered_log_variance.h"

#include <cmath>
#include <stdexcept>

namespace mindstep::decoder {

FilteredLogVariance::FilteredLogVariance(const Eigen::MatrixXd& filters,
                                         const Eigen::VectorXd& weights, double b, double window_n)
    : f_(filters),
      w_(weights),
      v_(Eigen::VectorXd::Zero(filters.rows())),
      y_(filters.rows()),
      b_(b),
      window_n_(window_n),
      value_(b) {
  if (weights.size() != filters.rows()) {
    throw std::invalid_argument("csp online: " + std::to_string(filters.rows()) + " filters but " +
                                std::to_string(weights.size()) + " weights");
  }
  if (!(window_n >= 1)) throw std::invalid_argument("csp online: window_n must be >= 1");
}

double FilteredLogVariance::update(const double* x) {
  if (f_.rows() == 0) return value_;
  y_.noalias() = f_ * Eigen::Map<const Eigen::VectorXd>(x, f_.cols());
  const double keep = first_ ? 0.0 : (window_n_ - 1.0) / window_n_;
  const double add = first_ ? 1.0 : 1.0 / window_n_;
  first_ = false;
  double a = b_;
  for (Eigen::Index i = 0; i < v_.size(); ++i) {
    v_(i) = keep * v_(i) + add * y_(i) * y_(i);
    a += w_(i) * std::log(std::max(v_(i), 1e-300));
  }
  value_ = a;
  return a;
}

void FilteredLogVariance::reset() {
  v_.setZero();
  first_ = true;
  value_ = b_;
}

}  // namespace mindstep::decoder
