#include "decoder/mdm.h"

#include "decoder/spd_math.h"

namespace mindstep::decoder {

void Mdm::fit(const TrialCovariances& train) {
  check_trials(train, "mdm");
  n_samples_ = train.n_samples;
  std::vector<Eigen::MatrixXd> plus, minus;
  for (std::size_t i = 0; i < train.size(); ++i) {
    (train.labels[i] > 0 ? plus : minus).push_back(oas_shrinkage(train.covs[i], n_samples_));
  }
  inv_sqrt_plus_ = spd_inv_sqrt(riemann_mean(plus));
  inv_sqrt_minus_ = spd_inv_sqrt(riemann_mean(minus));
}

double Mdm::score(const Eigen::MatrixXd& cov) const {
  const Eigen::MatrixXd c = oas_shrinkage(cov, n_samples_);
  const double dp = riemann_distance_from(inv_sqrt_plus_, c);
  const double dm = riemann_distance_from(inv_sqrt_minus_, c);
  return dm * dm - dp * dp;
}

}  // namespace mindstep::decoder
