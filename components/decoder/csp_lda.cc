#include "decoder/csp_lda.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "decoder/spd_math.h"

namespace mindstep::decoder {
namespace {

// The CSP filters: generalised eigenvectors of C+ v = l (C+ + C-) v, ordered by |l - 1/2|
// (the eigenvalue is the share of the filtered variance that belongs to class +1).
Eigen::MatrixXd csp_filters(const Eigen::MatrixXd& c_plus, const Eigen::MatrixXd& c_minus,
                            int count) {
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> eig(c_plus, c_plus + c_minus);
  if (eig.info() != Eigen::Success) throw std::invalid_argument("csp: eigen-decomposition failed");
  const Eigen::VectorXd& l = eig.eigenvalues();
  std::vector<Eigen::Index> order(static_cast<std::size_t>(l.size()));
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](Eigen::Index a, Eigen::Index b) {
    return std::abs(l(a) - 0.5) > std::abs(l(b) - 0.5);
  });
  const auto k = std::min<Eigen::Index>(count, l.size());
  Eigen::MatrixXd f(k, l.size());
  for (Eigen::Index i = 0; i < k; ++i) {
    f.row(i) = eig.eigenvectors().col(order[static_cast<std::size_t>(i)]).transpose();
  }
  return f;
}

}  // namespace

// No shrinkage here: the online decoder computes the same log-variances from C_t of eq. 6
// (FilteredLogVariance), where no per-trial sample count exists.
Eigen::VectorXd CspLda::features(const Eigen::MatrixXd& cov) const {
  return (filters_ * cov * filters_.transpose()).diagonal().array().max(1e-300).log();
}

void CspLda::fit(const TrialCovariances& train) {
  check_trials(train, "csp-lda");
  if (config_.filters < 1) throw std::invalid_argument("csp-lda: filters must be >= 1");
  n_samples_ = train.n_samples;
  const auto n = train.covs.front().rows();
  Eigen::MatrixXd sum[2] = {Eigen::MatrixXd::Zero(n, n), Eigen::MatrixXd::Zero(n, n)};
  double count[2] = {0, 0};
  for (std::size_t i = 0; i < train.size(); ++i) {
    const int k = train.labels[i] > 0 ? 0 : 1;
    sum[k] += config_.oas ? oas_shrinkage(train.covs[i], n_samples_) : train.covs[i];
    count[k] += 1;
  }
  filters_ = csp_filters(sum[0] / count[0], sum[1] / count[1], config_.filters);
  const auto d = filters_.rows();
  Eigen::VectorXd mean[2] = {Eigen::VectorXd::Zero(d), Eigen::VectorXd::Zero(d)};
  std::vector<Eigen::VectorXd> f;
  for (std::size_t i = 0; i < train.size(); ++i) {
    f.push_back(features(train.covs[i]));
    mean[train.labels[i] > 0 ? 0 : 1] += f.back();
  }
  mean[0] /= count[0];
  mean[1] /= count[1];
  Eigen::MatrixXd scatter = Eigen::MatrixXd::Zero(d, d);
  for (std::size_t i = 0; i < train.size(); ++i) {
    const Eigen::VectorXd r = f[i] - mean[train.labels[i] > 0 ? 0 : 1];
    scatter += r * r.transpose();
  }
  const double m = static_cast<double>(train.size());
  const Eigen::MatrixXd pooled = oas_shrinkage(scatter / std::max(m - 2.0, 1.0), m);
  w_ = pooled.ldlt().solve(mean[0] - mean[1]);
  b_ = -w_.dot(0.5 * (mean[0] + mean[1])) + std::log(count[0] / count[1]);
}

double CspLda::score_variances(const Eigen::Ref<const Eigen::VectorXd>& variances) const {
  return w_.dot(variances.array().max(1e-300).log().matrix()) + b_;
}

double CspLda::score(const Eigen::MatrixXd& cov) const { return w_.dot(features(cov)) + b_; }

}  // namespace mindstep::decoder
