#pragma once
// The paper's classifier (eq. 3-5, Tomioka & Mueller's spectrally regularised logistic
// regression: a = tr(W C) + b with the nuclear norm |W|_* as penalty) on trial covariances, with
// the feature map selectable so the literal method stays available next to the ones that work
// on real EEG:
//   kLiteral:  C / s, s = mean channel variance of the calibration (what train() does);
//   kTrace:    C / (tr C / n), each trial normalised to unit mean variance (removes the per-run
//              and per-trial power drift that dominates raw covariances);
//   kWhitened: P^{-1/2} C P^{-1/2}, P the Riemannian mean of the calibration trials (OAS); still
//              linear in C, so online it is eq. 3 with W' = P^{-1/2} W P^{-1/2};
//   kTangent:  log(P^{-1/2} C P^{-1/2}), the tangent space at P (the map TS+LR uses).
// lambda is picked per user by an inner stratified CV over a path lambda_max * fractions, where
// lambda_max is the smallest lambda at which W = 0 (so the grid does not depend on the units).

#include <cstdint>
#include <vector>

#include "decoder/trainer.h"
#include "decoder/trial_classifier.h"

namespace mindstep::decoder {

enum class SpectralFeatures { kLiteral, kTrace, kWhitened, kTangent };

struct SpectralLrConfig {
  SpectralFeatures features = SpectralFeatures::kTangent;
  /// lambda / lambda_max candidates; one value: no inner CV.
  std::vector<double> lambda_fractions = {0.5, 0.2, 0.1, 0.05, 0.02};
  std::size_t inner_folds = 3;
  std::uint64_t seed = 7;
  SolverConfig solver{200, 1e-5, 1e-3};
};

class SpectralLr : public TrialClassifier {
 public:
  explicit SpectralLr(SpectralLrConfig config = {}) : config_(std::move(config)) {}
  std::string name() const override;
  void fit(const TrialCovariances& train) override;
  double score(const Eigen::MatrixXd& cov) const override;
  std::unique_ptr<TrialClassifier> clone() const override {
    return std::make_unique<SpectralLr>(config_);
  }
  std::string describe() const override;

  /// After fit, for the linear maps (kLiteral, kWhitened): the W' and b with a = tr(W' C) + b on
  /// raw covariances (uV^2), i.e. a model of eq. 3 for the online recursion.
  Eigen::MatrixXd raw_weights() const;
  double bias() const { return b_; }

 private:
  Eigen::MatrixXd feature_matrix(const Eigen::MatrixXd& cov) const;
  SolverResult fit_lambda(const std::vector<Eigen::VectorXd>& rows, const std::vector<int>& labels,
                          double lambda, const SolverResult* warm = nullptr);
  double lambda_max(const std::vector<Eigen::VectorXd>& rows, const std::vector<int>& labels) const;

  SpectralLrConfig config_;
  std::size_t n_ = 0;
  double scale_ = 1.0;
  double n_samples_ = 0.0;
  Eigen::MatrixXd p_inv_sqrt_;
  Eigen::MatrixXd w_;
  double b_ = 0.0;
  double lambda_ = 0.0, fraction_ = 0.0, inner_auc_ = 0.0;
};

}  // namespace mindstep::decoder
