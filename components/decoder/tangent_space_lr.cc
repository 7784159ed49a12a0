#include "decoder/tangent_space_lr.h"

#include "decoder/spd_math.h"

namespace mindstep::decoder {

void TangentSpaceLr::fit(const TrialCovariances& train) {
  check_trials(train, "ts-lr");
  n_samples_ = train.n_samples;
  std::vector<Eigen::MatrixXd> covs;
  for (const auto& c : train.covs) covs.push_back(config_.oas ? oas_shrinkage(c, n_samples_) : c);
  p_inv_sqrt_ = spd_inv_sqrt(riemann_mean(covs));
  const auto d = static_cast<Eigen::Index>(covs.front().rows() * (covs.front().rows() + 1) / 2);
  Eigen::MatrixXd x(static_cast<Eigen::Index>(covs.size()), d);
  Eigen::VectorXd y(x.rows());
  for (Eigen::Index i = 0; i < x.rows(); ++i) {
    x.row(i) = tangent_vector(p_inv_sqrt_, covs[static_cast<std::size_t>(i)]).transpose();
    y(i) = train.labels[static_cast<std::size_t>(i)];
  }
  lr_ = fit_l2_logistic(x, y, config_.c);
}

double TangentSpaceLr::score(const Eigen::MatrixXd& cov) const {
  return lr_(tangent_vector(p_inv_sqrt_, config_.oas ? oas_shrinkage(cov, n_samples_) : cov));
}

}  // namespace mindstep::decoder
