#include "qp_test_problems.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mindstep::qp::test {
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

Eigen::MatrixXd gaussian(std::mt19937& rng, int rows, int cols) {
  std::normal_distribution<double> normal(0.0, 1.0);
  Eigen::MatrixXd m(rows, cols);
  for (int j = 0; j < cols; ++j) {
    for (int i = 0; i < rows; ++i) m(i, j) = normal(rng);
  }
  return m;
}
}  // namespace

QpProblem DenseQp::view() const {
  return QpProblem{.H = H,
                   .g = g,
                   .A_eq = A_eq,
                   .b_eq = b_eq,
                   .C = C,
                   .c_lower = c_lower,
                   .c_upper = c_upper,
                   .x_lower = x_lower,
                   .x_upper = x_upper};
}

double DenseQp::objective(const Eigen::VectorXd& x) const { return 0.5 * x.dot(H * x) + g.dot(x); }

DenseQp unconstrained_qp(const Eigen::MatrixXd& H, const Eigen::VectorXd& g) {
  DenseQp qp;
  qp.H = H;
  qp.g = g;
  qp.A_eq.resize(0, H.rows());
  qp.b_eq.resize(0);
  qp.C.resize(0, H.rows());
  qp.c_lower.resize(0);
  qp.c_upper.resize(0);
  return qp;
}

void add_inequality(DenseQp* qp, const Eigen::RowVectorXd& row, double lower, double upper) {
  const Eigen::Index m = qp->C.rows();
  qp->C.conservativeResize(m + 1, Eigen::NoChange);
  qp->C.row(m) = row;
  qp->c_lower.conservativeResize(m + 1);
  qp->c_upper.conservativeResize(m + 1);
  qp->c_lower[m] = lower;
  qp->c_upper[m] = upper;
}

void add_equality(DenseQp* qp, const Eigen::RowVectorXd& row, double b) {
  const Eigen::Index m = qp->A_eq.rows();
  qp->A_eq.conservativeResize(m + 1, Eigen::NoChange);
  qp->A_eq.row(m) = row;
  qp->b_eq.conservativeResize(m + 1);
  qp->b_eq[m] = b;
}

DenseQp random_feasible_qp(std::mt19937& rng, const RandomQpShape& shape) {
  const int n = shape.n;
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  DenseQp qp;
  const Eigen::MatrixXd M = gaussian(rng, n, n);
  qp.H = M.transpose() * M / n + shape.hessian_ridge * Eigen::MatrixXd::Identity(n, n);
  const Eigen::VectorXd x0 = gaussian(rng, n, 1);
  qp.g = -qp.H * (x0 + shape.target_offset * gaussian(rng, n, 1));
  qp.feasible_point = x0;
  qp.A_eq = gaussian(rng, shape.m_eq, n);
  qp.b_eq = qp.A_eq * x0;
  qp.C = gaussian(rng, shape.m_in, n);
  const Eigen::VectorXd cx0 = qp.C * x0;
  qp.c_lower.resize(shape.m_in);
  qp.c_upper.resize(shape.m_in);
  auto slack = [&]() {
    return uniform(rng) < shape.zero_slack_probability ? 0.0 : shape.max_slack * uniform(rng);
  };
  for (int i = 0; i < shape.m_in; ++i) {
    const double kind = uniform(rng);
    if (kind < 1.0 / 3.0) {
      qp.c_lower[i] = cx0[i] - slack();
      qp.c_upper[i] = kInf;
    } else if (kind < 2.0 / 3.0) {
      qp.c_lower[i] = -kInf;
      qp.c_upper[i] = cx0[i] + slack();
    } else {
      qp.c_lower[i] = cx0[i] - slack();
      qp.c_upper[i] = cx0[i] + slack();
    }
  }
  if (shape.bounds) {
    qp.x_lower.resize(n);
    qp.x_upper.resize(n);
    for (int i = 0; i < n; ++i) {
      qp.x_lower[i] = uniform(rng) < 0.2 ? -kInf : x0[i] - 0.2 - uniform(rng);
      qp.x_upper[i] = uniform(rng) < 0.2 ? kInf : x0[i] + 0.2 + uniform(rng);
    }
  }
  return qp;
}

KktResiduals kkt_residuals(const DenseQp& qp, const Eigen::VectorXd& x,
                           const Eigen::VectorXd& lambda_eq, const Eigen::VectorXd& lambda_in,
                           const Eigen::VectorXd& lambda_bound) {
  KktResiduals k;
  Eigen::VectorXd grad = qp.H * x + qp.g;
  if (qp.A_eq.rows() > 0) grad -= qp.A_eq.transpose() * lambda_eq;
  if (qp.C.rows() > 0) grad -= qp.C.transpose() * lambda_in;
  if (qp.x_lower.size() > 0) grad -= lambda_bound;
  k.stationarity = grad.lpNorm<Eigen::Infinity>();

  auto side = [&k](double value, double lower, double upper, double lambda) {
    k.primal = std::max({k.primal, lower - value, value - upper});
    if (lambda > 0.0) {
      k.dual = std::max(k.dual, std::isfinite(lower) ? 0.0 : lambda);
      if (std::isfinite(lower))
        k.complementarity = std::max(k.complementarity, lambda * std::abs(value - lower));
    } else if (lambda < 0.0) {
      k.dual = std::max(k.dual, std::isfinite(upper) ? 0.0 : -lambda);
      if (std::isfinite(upper))
        k.complementarity = std::max(k.complementarity, -lambda * std::abs(upper - value));
    }
  };
  if (qp.A_eq.rows() > 0) {
    k.primal = std::max(k.primal, (qp.A_eq * x - qp.b_eq).lpNorm<Eigen::Infinity>());
  }
  const Eigen::VectorXd cx = qp.C.rows() > 0 ? Eigen::VectorXd(qp.C * x) : Eigen::VectorXd();
  for (int i = 0; i < qp.C.rows(); ++i) side(cx[i], qp.c_lower[i], qp.c_upper[i], lambda_in[i]);
  for (int i = 0; i < qp.x_lower.size(); ++i) {
    side(x[i], qp.x_lower[i], qp.x_upper[i], lambda_bound[i]);
  }
  return k;
}

}  // namespace mindstep::qp::test
