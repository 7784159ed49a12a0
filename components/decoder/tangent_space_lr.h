#pragma once
// The MOABB/pyRiemann "TS + LR" pipeline: OAS shrinkage covariance -> affine-invariant mean P of
// the calibration trials -> tangent vectors log(P^{-1/2} C P^{-1/2}) -> L2 logistic regression.
// Whitening by the user's own mean removes what dominates raw covariances (overall power, the
// head's volume conduction), so the linear model sees relative changes only.

#include "decoder/l2_logistic.h"
#include "decoder/trial_classifier.h"

namespace mindstep::decoder {

struct TangentSpaceLrConfig {
  double c = 1.0;  ///< inverse L2 strength (scikit-learn's default, as in MOABB)
  bool oas = true;
};

class TangentSpaceLr : public TrialClassifier {
 public:
  explicit TangentSpaceLr(TangentSpaceLrConfig config = {}) : config_(config) {}
  std::string name() const override { return "ts-lr"; }
  void fit(const TrialCovariances& train) override;
  double score(const Eigen::MatrixXd& cov) const override;
  std::unique_ptr<TrialClassifier> clone() const override {
    return std::make_unique<TangentSpaceLr>(config_);
  }

  const Eigen::MatrixXd& reference_inv_sqrt() const { return p_inv_sqrt_; }
  const LinearScore& linear() const { return lr_; }
  double n_samples() const { return n_samples_; }

 private:
  TangentSpaceLrConfig config_;
  Eigen::MatrixXd p_inv_sqrt_;
  LinearScore lr_;
  double n_samples_ = 0.0;
};

}  // namespace mindstep::decoder
