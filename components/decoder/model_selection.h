#pragma once
// Per-user model selection, as BCI calibrations do it: each candidate decoder is cross-validated
// on the user's calibration trials only, the one with the best mean fold AUC is refitted on all
// of them, and its CV figures are kept so the session can say whether the user's model works.

#include <cstdint>
#include <memory>
#include <vector>

#include "decoder/trial_classifier.h"

namespace mindstep::decoder {

struct CvFigures {
  double auc = 0.0;       ///< mean over folds of the AUC within each test fold (MOABB's score)
  double accuracy = 0.0;  ///< sign(score) == label over all test trials
  std::vector<double> fold_auc;
};

/// Stratified shuffled k-fold CV of a fresh clone of `prototype` per fold; scores of each trial
/// from the fold it was tested in go to `scores` when given. Throws std::invalid_argument as
/// stratified_folds and the classifier.
CvFigures cross_validate_trials(const TrialClassifier& prototype, const TrialCovariances& trials,
                                std::size_t folds, std::uint64_t seed,
                                std::vector<double>* scores = nullptr);

class SelectedClassifier : public TrialClassifier {
 public:
  SelectedClassifier(std::vector<std::shared_ptr<const TrialClassifier>> candidates,
                     std::size_t folds = 5, std::uint64_t seed = 11, std::string name = "selected");
  std::string name() const override { return name_; }
  void fit(const TrialCovariances& train) override;
  double score(const Eigen::MatrixXd& cov) const override { return chosen_->score(cov); }
  std::unique_ptr<TrialClassifier> clone() const override {
    return std::make_unique<SelectedClassifier>(candidates_, folds_, seed_, name_);
  }
  std::string describe() const override;

  const TrialClassifier& chosen() const { return *chosen_; }
  /// CV figures of each candidate, in candidate order.
  const std::vector<CvFigures>& candidate_figures() const { return figures_; }
  const CvFigures& chosen_figures() const { return figures_[best_]; }

 private:
  std::vector<std::shared_ptr<const TrialClassifier>> candidates_;
  std::size_t folds_;
  std::uint64_t seed_;
  std::string name_;
  std::vector<CvFigures> figures_;
  std::size_t best_ = 0;
  std::unique_ptr<TrialClassifier> chosen_;
};

}  // namespace mindstep::decoder
