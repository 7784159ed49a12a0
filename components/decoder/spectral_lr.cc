#include "decoder/spectral_lr.h"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "decoder/evaluation.h"
#include "decoder/logistic_output.h"
#include "decoder/spd_math.h"
#include "decoder/symmetric_features.h"

namespace mindstep::decoder {
namespace {

Eigen::MatrixXd stack(const std::vector<Eigen::VectorXd>& rows,
                      const std::vector<std::size_t>& idx) {
  Eigen::MatrixXd x(static_cast<Eigen::Index>(idx.size()), rows.front().size());
  for (std::size_t i = 0; i < idx.size(); ++i) x.row(static_cast<Eigen::Index>(i)) = rows[idx[i]];
  return x;
}

Eigen::VectorXd label_vector(const std::vector<int>& labels, const std::vector<std::size_t>& idx) {
  Eigen::VectorXd y(static_cast<Eigen::Index>(idx.size()));
  for (std::size_t i = 0; i < idx.size(); ++i) y(static_cast<Eigen::Index>(i)) = labels[idx[i]];
  return y;
}

std::vector<std::size_t> all_of(std::size_t n) {
  std::vector<std::size_t> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = i;
  return v;
}

const char* feature_name(SpectralFeatures f) {
  switch (f) {
    case SpectralFeatures::kLiteral:
      return "paper-literal";
    case SpectralFeatures::kTrace:
      return "paper-trace";
    case SpectralFeatures::kWhitened:
      return "paper-whitened";
    case SpectralFeatures::kTangent:
      return "paper-tangent";
  }
  return "paper";
}

}  // namespace

std::string SpectralLr::name() const { return feature_name(config_.features); }

std::string SpectralLr::describe() const {
  char buf[160];
  std::snprintf(buf, sizeof buf, "%s (lambda = %.3g = %.3g lambda_max, inner CV AUC %.3f)",
                name().c_str(), lambda_, fraction_, inner_auc_);
  return buf;
}

Eigen::MatrixXd SpectralLr::feature_matrix(const Eigen::MatrixXd& cov) const {
  switch (config_.features) {
    case SpectralFeatures::kLiteral:
      return cov / scale_;
    case SpectralFeatures::kTrace:
      return cov * (static_cast<double>(n_) / cov.trace());
    case SpectralFeatures::kWhitened:
      return p_inv_sqrt_ * cov * p_inv_sqrt_;
    case SpectralFeatures::kTangent:
      return spd_log(p_inv_sqrt_ * oas_shrinkage(cov, n_samples_) * p_inv_sqrt_);
  }
  return cov;
}

double SpectralLr::lambda_max(const std::vector<Eigen::VectorXd>& rows,
                              const std::vector<int>& labels) const {
  // At W = 0 and the prior bias, 0 is optimal iff the spectral norm of the loss gradient is at
  // most lambda (subgradient of the nuclear norm: the unit ball of the spectral norm).
  double plus = 0;
  for (const int l : labels) plus += l > 0 ? 1 : 0;
  const double p0 = plus / static_cast<double>(labels.size());
  Eigen::VectorXd g = Eigen::VectorXd::Zero(rows.front().size());
  for (std::size_t i = 0; i < rows.size(); ++i) g += (p0 - (labels[i] > 0 ? 1.0 : 0.0)) * rows[i];
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(from_svec(g, n_), Eigen::EigenvaluesOnly);
  return std::max(eig.eigenvalues().cwiseAbs().maxCoeff(), 1e-12);
}

SolverResult SpectralLr::fit_lambda(const std::vector<Eigen::VectorXd>& rows,
                                    const std::vector<int>& labels, double lambda,
                                    const SolverResult* warm) {
  const auto idx = all_of(rows.size());
  const Eigen::MatrixXd x = stack(rows, idx);
  const Eigen::VectorXd y = label_vector(labels, idx);
  SolverResult r = solve_spectral_logistic(x, y, Eigen::VectorXd::Ones(x.rows()), n_, lambda, 1.0,
                                           config_.solver, {}, warm);
  w_ = r.w;
  b_ = r.b;
  return r;
}

void SpectralLr::fit(const TrialCovariances& train) {
  check_trials(train, name().c_str());
  if (config_.lambda_fractions.empty()) throw std::invalid_argument("spectral lr: no lambda");
  n_ = static_cast<std::size_t>(train.covs.front().rows());
  n_samples_ = train.n_samples;
  scale_ = 0;
  std::vector<Eigen::MatrixXd> shrunk;
  for (const auto& c : train.covs) {
    scale_ += c.trace() / static_cast<double>(n_ * train.size());
    shrunk.push_back(oas_shrinkage(c, n_samples_));
  }
  if (config_.features == SpectralFeatures::kWhitened ||
      config_.features == SpectralFeatures::kTangent) {
    p_inv_sqrt_ = spd_inv_sqrt(riemann_mean(shrunk));
  }
  std::vector<Eigen::VectorXd> rows;
  for (const auto& c : train.covs) rows.push_back(svec(feature_matrix(c)));
  const double lmax = lambda_max(rows, train.labels);
  fraction_ = config_.lambda_fractions.front();
  inner_auc_ = 0.0;
  if (config_.lambda_fractions.size() > 1) {
    // Inner CV on the calibration trials only (the features' reference P is from all of them,
    // which sees no labels, so the inner folds are not optimistic about W).
    std::vector<int> testable;
    for (std::size_t i = 0; i < train.size(); ++i) {
      if (!train.is_train_only(i)) testable.push_back(train.labels[i]);
    }
    const auto testable_fold = stratified_folds(testable, config_.inner_folds, config_.seed);
    std::vector<std::size_t> fold(train.size(), config_.inner_folds);  // train-only: never tested
    for (std::size_t i = 0, j = 0; i < train.size(); ++i) {
      if (!train.is_train_only(i)) fold[i] = testable_fold[j++];
    }
    // Folds outer, the lambda path inner (decreasing, each solve warm-started from the last).
    const std::size_t nl = config_.lambda_fractions.size();
    std::vector<double> auc(nl, 0.0);
    for (std::size_t k = 0; k < config_.inner_folds; ++k) {
      std::vector<Eigen::VectorXd> tr_rows;
      std::vector<int> tr_labels;
      std::vector<std::size_t> te;
      for (std::size_t i = 0; i < rows.size(); ++i) {
        if (fold[i] == k) {
          te.push_back(i);
        } else {
          tr_rows.push_back(rows[i]);
          tr_labels.push_back(train.labels[i]);
        }
      }
      SolverResult previous;
      for (std::size_t j = 0; j < nl; ++j) {
        previous = fit_lambda(tr_rows, tr_labels, config_.lambda_fractions[j] * lmax,
                              j > 0 ? &previous : nullptr);
        const Eigen::VectorXd wv = svec(w_);
        std::vector<double> s;
        std::vector<int> l;
        for (const auto i : te) {
          s.push_back(rows[i].dot(wv) + b_);
          l.push_back(train.labels[i]);
        }
        auc[j] += roc_auc(s, l) / static_cast<double>(config_.inner_folds);
      }
    }
    double best = -1;
    for (std::size_t j = 0; j < nl; ++j) {
      if (auc[j] > best + 1e-9) {
        best = auc[j];
        fraction_ = config_.lambda_fractions[j];
      }
    }
    inner_auc_ = best;
  }
  lambda_ = fraction_ * lmax;
  fit_lambda(rows, train.labels, lambda_);
}

double SpectralLr::score(const Eigen::MatrixXd& cov) const {
  return (w_.array() * feature_matrix(cov).array()).sum() + b_;
}

Eigen::MatrixXd SpectralLr::raw_weights() const {
  switch (config_.features) {
    case SpectralFeatures::kLiteral:
      return w_ / scale_;
    case SpectralFeatures::kWhitened:
      return p_inv_sqrt_ * w_ * p_inv_sqrt_;
    default:
      throw std::logic_error(name() + " is not linear in the covariance");
  }
}

}  // namespace mindstep::decoder
