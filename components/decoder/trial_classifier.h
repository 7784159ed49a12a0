#pragma once
// A classifier of trial covariance matrices (the offline side of every selectable decoder):
// fitted on the labelled epoch covariances of a calibration, it scores a covariance with a real
// number whose sign is the class (> 0: k = +1, imagined left) and whose order gives the ROC AUC.

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

namespace mindstep::decoder {

/// Labelled sample covariances of equal-length epochs (uV^2, channels x channels).
struct TrialCovariances {
  std::vector<Eigen::MatrixXd> covs;
  std::vector<int> labels;  ///< +1 or -1 per trial
  /// Per trial, 1 when it only ever trains (e.g. executed-movement trials added to an imagery
  /// calibration): cross-validation never tests on it and puts it in every training fold.
  /// Empty: no such trial.
  std::vector<char> train_only;
  double n_samples = 0.0;  ///< samples per epoch (the shrinkage estimators need it)

  std::size_t size() const { return covs.size(); }
  bool is_train_only(std::size_t i) const { return !train_only.empty() && train_only[i]; }
  /// The trials listed in `index`, in that order.
  TrialCovariances subset(const std::vector<std::size_t>& index) const;
  /// Appends `other`'s trials, marked train-only.
  void append_train_only(const TrialCovariances& other);
};

class TrialClassifier {
 public:
  virtual ~TrialClassifier() = default;
  /// Short name as `evaluate --decoders` spells it.
  virtual std::string name() const = 0;
  /// Throws std::invalid_argument when a class is missing or sizes disagree.
  virtual void fit(const TrialCovariances& train) = 0;
  /// After fit: > 0 favours k = +1. `cov` is a sample covariance from n_samples samples.
  virtual double score(const Eigen::MatrixXd& cov) const = 0;
  /// A fresh, untrained copy with the same settings (for cross-validation).
  virtual std::unique_ptr<TrialClassifier> clone() const = 0;
  /// After fit: the settings the fit chose (lambda, the selected candidate and its CV AUC...).
  virtual std::string describe() const { return name(); }
};

/// Throws std::invalid_argument unless labels are +1/-1 of both classes, matching covs.
void check_trials(const TrialCovariances& t, const char* who);

}  // namespace mindstep::decoder
