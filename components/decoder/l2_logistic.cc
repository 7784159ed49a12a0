#include "decoder/l2_logistic.h"

#include <Eigen/LU>
#include <cmath>
#include <stdexcept>

#include "decoder/logistic_output.h"

namespace mindstep::decoder {
namespace {

// J(alpha, b) = 1/2 alpha^T K alpha + C sum ln(1 + exp(-y z)), z = K alpha + b.
double objective(const Eigen::MatrixXd& k, const Eigen::VectorXd& alpha, double b,
                 const Eigen::VectorXd& y, double c) {
  const Eigen::VectorXd z = (k * alpha).array() + b;
  double loss = 0;
  for (Eigen::Index i = 0; i < z.size(); ++i) loss += log1p_exp_neg(y(i) * z(i));
  return 0.5 * alpha.dot(k * alpha) + c * loss;
}

}  // namespace

LinearScore fit_l2_logistic(const Eigen::MatrixXd& x, const Eigen::VectorXd& labels, double c,
                            int max_iterations) {
  const Eigen::Index m = x.rows();
  if (labels.size() != m || m == 0) throw std::invalid_argument("l2 logistic: sizes differ");
  if (!(c > 0)) throw std::invalid_argument("l2 logistic: C must be > 0");
  const Eigen::Index n_plus = (labels.array() > 0).count();
  if (n_plus == 0 || n_plus == m) throw std::invalid_argument("l2 logistic: need both classes");
  const Eigen::MatrixXd k = x * x.transpose();
  // In the 0/1 coding t = (y + 1) / 2 with p = sigma(z): grad_alpha = K (alpha + C (p - t)),
  // grad_b = C 1^T (p - t). Factoring K out of the alpha rows of the Newton system (the step
  // stays in the span of the rows) leaves (m + 1) x (m + 1):
  //   (C S K + I) d_alpha + C S 1 d_b = -(alpha + C (p - t)),  C 1^T S K d_alpha + C 1^T S 1 d_b
  //   = -C 1^T (p - t),  with S = diag(p (1 - p)).
  Eigen::VectorXd alpha = Eigen::VectorXd::Zero(m);
  double b = std::log(static_cast<double>(n_plus) / static_cast<double>(m - n_plus));
  const Eigen::VectorXd t = (labels.array() + 1.0) * 0.5;
  double j = objective(k, alpha, b, labels, c);
  Eigen::MatrixXd a(m + 1, m + 1);
  Eigen::VectorXd rhs(m + 1);
  for (int it = 0; it < max_iterations; ++it) {
    const Eigen::VectorXd z = (k * alpha).array() + b;
    Eigen::VectorXd p(m), s(m);
    for (Eigen::Index i = 0; i < m; ++i) {
      p(i) = probability_plus(z(i));
      s(i) = std::max(p(i) * (1.0 - p(i)), 1e-12);
    }
    a.topLeftCorner(m, m) = c * s.asDiagonal() * k;
    a.topLeftCorner(m, m).diagonal().array() += 1.0;
    a.topRightCorner(m, 1) = c * s;
    a.bottomLeftCorner(1, m) = c * (s.transpose() * k);
    a(m, m) = c * s.sum();
    rhs.head(m) = -(alpha + c * (p - t));
    rhs(m) = -c * (p - t).sum();
    const Eigen::VectorXd step = a.partialPivLu().solve(rhs);
    // Backtracking keeps J monotone where the quadratic model overshoots (separable data).
    double scale = 1.0, j_new = j;
    for (int bt = 0; bt < 30; ++bt, scale *= 0.5) {
      j_new = objective(k, alpha + scale * step.head(m), b + scale * step(m), labels, c);
      if (j_new <= j) break;
    }
    alpha += scale * step.head(m);
    b += scale * step(m);
    const double gain = j - j_new;
    j = j_new;
    if (gain <= 1e-10 * std::max(std::abs(j), 1.0)) break;
  }
  return {x.transpose() * alpha, b};
}

}  // namespace mindstep::decoder
