#include "decoder/spd_math.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace mindstep::decoder {
namespace {
double inv_sqrt(double x) { return 1.0 / std::sqrt(x); }
double sqrt_of(double x) { return std::sqrt(x); }
double log_of(double x) { return std::log(x); }
double exp_of(double x) { return std::exp(x); }
}  // namespace

Eigen::MatrixXd spd_apply(const Eigen::MatrixXd& m, double (*f)(double), double floor) {
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(m);
  Eigen::VectorXd s = eig.eigenvalues();
  const double lo = floor * std::max(s.maxCoeff(), 1e-300);
  for (Eigen::Index i = 0; i < s.size(); ++i) s(i) = f(floor > 0 ? std::max(s(i), lo) : s(i));
  const auto& u = eig.eigenvectors();
  return u * s.asDiagonal() * u.transpose();
}

Eigen::MatrixXd spd_sqrt(const Eigen::MatrixXd& m) { return spd_apply(m, sqrt_of); }
Eigen::MatrixXd spd_inv_sqrt(const Eigen::MatrixXd& m) { return spd_apply(m, inv_sqrt); }
Eigen::MatrixXd spd_log(const Eigen::MatrixXd& m) { return spd_apply(m, log_of); }
Eigen::MatrixXd spd_exp(const Eigen::MatrixXd& m) { return spd_apply(m, exp_of, 0.0); }

double riemann_distance_from(const Eigen::MatrixXd& a_inv_sqrt, const Eigen::MatrixXd& b) {
  const Eigen::MatrixXd m = a_inv_sqrt * b * a_inv_sqrt;
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(m, Eigen::EigenvaluesOnly);
  double d2 = 0;
  for (Eigen::Index i = 0; i < eig.eigenvalues().size(); ++i) {
    const double l = std::log(std::max(eig.eigenvalues()(i), 1e-300));
    d2 += l * l;
  }
  return std::sqrt(d2);
}

double riemann_distance(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return riemann_distance_from(spd_inv_sqrt(a), b);
}

Eigen::MatrixXd euclid_mean(const std::vector<Eigen::MatrixXd>& covs) {
  if (covs.empty()) throw std::invalid_argument("mean of no matrices");
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(covs.front().rows(), covs.front().cols());
  for (const auto& c : covs) m += c;
  return m / static_cast<double>(covs.size());
}

Eigen::MatrixXd riemann_mean(const std::vector<Eigen::MatrixXd>& covs, double tolerance,
                             int max_iterations) {
  Eigen::MatrixXd p = euclid_mean(covs);
  const auto n = p.rows();
  for (int it = 0; it < max_iterations; ++it) {
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(p);
    const auto& u = eig.eigenvectors();
    const Eigen::VectorXd s = eig.eigenvalues().cwiseMax(1e-300);
    const Eigen::MatrixXd half = u * s.cwiseSqrt().asDiagonal() * u.transpose();
    const Eigen::MatrixXd inv_half = u * s.cwiseSqrt().cwiseInverse().asDiagonal() * u.transpose();
    // Mean of the logs at p: the Riemannian gradient; step along it by one (the fixed point).
    Eigen::MatrixXd g = Eigen::MatrixXd::Zero(n, n);
    for (const auto& c : covs) g += spd_log(inv_half * c * inv_half);
    g /= static_cast<double>(covs.size());
    p = half * spd_exp(g) * half;
    p = 0.5 * (p + p.transpose());
    if (g.norm() < tolerance) break;
  }
  return p;
}

Eigen::VectorXd tangent_vector(const Eigen::MatrixXd& p_inv_sqrt, const Eigen::MatrixXd& c) {
  const Eigen::MatrixXd l = spd_log(p_inv_sqrt * c * p_inv_sqrt);
  const auto n = l.rows();
  Eigen::VectorXd v(n * (n + 1) / 2);
  Eigen::Index k = 0;
  for (Eigen::Index i = 0; i < n; ++i) {
    v(k++) = l(i, i);
    for (Eigen::Index j = i + 1; j < n; ++j) v(k++) = std::sqrt(2.0) * l(i, j);
  }
  return v;
}

Eigen::MatrixXd oas_shrinkage(const Eigen::MatrixXd& s, double n_samples) {
  const double p = static_cast<double>(s.rows());
  const double mu = s.trace() / p;
  // The sklearn/pyRiemann form of the OAS coefficient: with alpha = mean(S^2), mu = tr(S)/p.
  const double alpha = s.squaredNorm() / (p * p);
  const double num = alpha + mu * mu;
  const double den = (n_samples + 1.0) * (alpha - mu * mu / p);
  const double rho = den == 0 ? 1.0 : std::min(num / den, 1.0);
  Eigen::MatrixXd out = (1.0 - rho) * s;
  out.diagonal().array() += rho * mu;
  return out;
}

}  // namespace mindstep::decoder
