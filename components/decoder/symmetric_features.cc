#include "decoder/symmetric_features.h"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace mindstep::decoder {

void svec_lower(const Eigen::MatrixXd& a, double* out) {
  const Eigen::Index n = a.rows();
  const double r2 = std::numbers::sqrt2;
  std::size_t k = 0;
  for (Eigen::Index j = 0; j < n; ++j) {
    const double* col = a.data() + j * n;
    out[k++] = col[j];
    for (Eigen::Index i = j + 1; i < n; ++i) out[k++] = r2 * col[i];
  }
}

Eigen::VectorXd svec(const Eigen::MatrixXd& a) {
  if (a.rows() != a.cols()) {
    throw std::invalid_argument("svec: matrix must be square, got " + std::to_string(a.rows()) +
                                "x" + std::to_string(a.cols()));
  }
  Eigen::VectorXd v(static_cast<Eigen::Index>(svec_size(static_cast<std::size_t>(a.rows()))));
  svec_lower(a, v.data());
  return v;
}

Eigen::MatrixXd from_svec(const Eigen::Ref<const Eigen::VectorXd>& v, std::size_t n) {
  if (static_cast<std::size_t>(v.size()) != svec_size(n)) {
    throw std::invalid_argument("from_svec: vector has " + std::to_string(v.size()) +
                                " entries, a " + std::to_string(n) + "x" + std::to_string(n) +
                                " symmetric matrix needs " + std::to_string(svec_size(n)));
  }
  const auto ni = static_cast<Eigen::Index>(n);
  Eigen::MatrixXd a(ni, ni);
  const double inv_r2 = 1.0 / std::numbers::sqrt2;
  Eigen::Index k = 0;
  for (Eigen::Index j = 0; j < ni; ++j) {
    a(j, j) = v(k++);
    for (Eigen::Index i = j + 1; i < ni; ++i) {
      a(i, j) = a(j, i) = inv_r2 * v(k++);
    }
  }
  return a;
}

}  // namespace mindstep::decoder
