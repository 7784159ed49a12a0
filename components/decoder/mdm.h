#pragma once
// Minimum distance to Riemannian mean (Barachant et al. 2012): the affine-invariant mean of each
// class's OAS trial covariances; a trial scores d^2(C, P-) - d^2(C, P+) (> 0: nearer class +1).

#include "decoder/trial_classifier.h"

namespace mindstep::decoder {

class Mdm : public TrialClassifier {
 public:
  std::string name() const override { return "mdm"; }
  void fit(const TrialCovariances& train) override;
  double score(const Eigen::MatrixXd& cov) const override;
  std::unique_ptr<TrialClassifier> clone() const override { return std::make_unique<Mdm>(); }

 private:
  Eigen::MatrixXd inv_sqrt_plus_, inv_sqrt_minus_;
  double n_samples_ = 0.0;
};

}  // namespace mindstep::decoder
