#pragma once
// CSP + LDA, the classic motor-imagery pipeline (MOABB's "CSP+LDA"), regularised: common
// spatial patterns from the class means of the OAS-shrunk trial covariances (generalised
// eigenvectors of (C+, C+ + C-), the `filters` most discriminative), log-variance features, and a
// linear discriminant whose pooled covariance is shrunk by OAS (8 features from some 36 trials).

#include <Eigen/Core>

#include "decoder/trial_classifier.h"

namespace mindstep::decoder {

struct CspLdaConfig {
  int filters = 8;
  bool oas = true;  ///< shrink the trial covariances before the class means
};

class CspLda : public TrialClassifier {
 public:
  explicit CspLda(CspLdaConfig config = {}) : config_(config) {}
  std::string name() const override { return "csp-lda"; }
  void fit(const TrialCovariances& train) override;
  double score(const Eigen::MatrixXd& cov) const override;
  std::unique_ptr<TrialClassifier> clone() const override {
    return std::make_unique<CspLda>(config_);
  }

  /// filters x channels; the online decoder runs them on x_t and keeps their variances.
  const Eigen::MatrixXd& filters() const { return filters_; }
  /// LDA on log-variances: score = w . log(diag(F C F^T)) + b.
  const Eigen::VectorXd& lda_weights() const { return w_; }
  double lda_bias() const { return b_; }
  /// The LDA score from the filtered variances (what the online decoder computes per step).
  double score_variances(const Eigen::Ref<const Eigen::VectorXd>& variances) const;

 private:
  Eigen::VectorXd features(const Eigen::MatrixXd& cov) const;

  CspLdaConfig config_;
  Eigen::MatrixXd filters_;
  Eigen::VectorXd w_;
  double b_ = 0.0;
  double n_samples_ = 0.0;
};

}  // namespace mindstep::decoder
