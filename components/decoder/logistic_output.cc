#include "decoder/logistic_output.h"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <stdexcept>
#include <string>

namespace mindstep::decoder {

double logit(const Eigen::MatrixXd& w, double b, const Eigen::MatrixXd& c) {
  if (w.rows() != c.rows() || w.cols() != c.cols()) {
    throw std::invalid_argument("logit: W is " + std::to_string(w.rows()) + "x" +
                                std::to_string(w.cols()) + " but C is " + std::to_string(c.rows()) +
                                "x" + std::to_string(c.cols()));
  }
  return w.cwiseProduct(c).sum() + b;
}

double probability_plus(double a) {
  if (a >= 0) return 1.0 / (1.0 + std::exp(-a));
  const double e = std::exp(a);
  return e / (1.0 + e);
}

double probability_minus(double a) { return probability_plus(-a); }

double log1p_exp_neg(double z) {
  return z > 0 ? std::log1p(std::exp(-z)) : -z + std::log1p(std::exp(z));
}

IncrementalLogit::IncrementalLogit(const Eigen::MatrixXd& w, double b, double window_n)
    : b_(b), window_n_(window_n) {
  if (w.rows() != w.cols() || w.rows() == 0) {
    throw std::invalid_argument("incremental logit: W must be square and non-empty, got " +
                                std::to_string(w.rows()) + "x" + std::to_string(w.cols()));
  }
  if (!(window_n >= 1)) {
    throw std::invalid_argument("incremental logit: window N must be >= 1, got " +
                                std::to_string(window_n));
  }
  const Eigen::MatrixXd sym = 0.5 * (w + w.transpose());
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(sym);
  const Eigen::VectorXd& ev = eig.eigenvalues();
  const double cut = 1e-12 * ev.cwiseAbs().maxCoeff();
  Eigen::Index r = 0;
  for (Eigen::Index i = 0; i < ev.size(); ++i) r += std::abs(ev(i)) > cut ? 1 : 0;
  v_.resize(w.rows(), r);
  s_.resize(r);
  Eigen::Index k = 0;
  for (Eigen::Index i = 0; i < ev.size(); ++i) {
    if (std::abs(ev(i)) > cut) {
      v_.col(k) = eig.eigenvectors().col(i);
      s_(k) = ev(i);
      ++k;
    }
  }
  y_.resize(r);
}

double IncrementalLogit::update(const double* x) {
  Eigen::Map<const Eigen::VectorXd> xv(x, v_.rows());
  y_.noalias() = v_.transpose() * xv;
  const double q = s_.dot(y_.cwiseAbs2());
  if (first_) {
    quad_ = q;
    first_ = false;
  } else {
    quad_ = q / window_n_ + (window_n_ - 1.0) / window_n_ * quad_;
  }
  return quad_ + b_;
}

void IncrementalLogit::reset() {
  quad_ = 0.0;
  first_ = true;
}

}  // namespace mindstep::decoder
