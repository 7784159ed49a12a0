#include "decoder/model_selection.h"

#include <cstdio>
#include <stdexcept>

#include "decoder/evaluation.h"

namespace mindstep::decoder {

CvFigures cross_validate_trials(const TrialClassifier& prototype, const TrialCovariances& trials,
                                std::size_t folds, std::uint64_t seed,
                                std::vector<double>* scores) {
  check_trials(trials, "cross-validation");
  // Folds over the testable trials only; train-only ones join every training fold.
  std::vector<std::size_t> testable;
  std::vector<int> testable_labels;
  for (std::size_t i = 0; i < trials.size(); ++i) {
    if (trials.is_train_only(i)) continue;
    testable.push_back(i);
    testable_labels.push_back(trials.labels[i]);
  }
  const auto testable_fold = stratified_folds(testable_labels, folds, seed);
  std::vector<std::size_t> fold(trials.size(), folds);  // folds: never tested
  for (std::size_t j = 0; j < testable.size(); ++j) fold[testable[j]] = testable_fold[j];
  CvFigures out;
  std::size_t correct = 0;
  if (scores) scores->assign(trials.size(), 0.0);
  for (std::size_t k = 0; k < folds; ++k) {
    std::vector<std::size_t> tr, te;
    for (std::size_t i = 0; i < trials.size(); ++i) (fold[i] == k ? te : tr).push_back(i);
    auto model = prototype.clone();
    model->fit(trials.subset(tr));
    std::vector<double> s;
    std::vector<int> l;
    for (const auto i : te) {
      s.push_back(model->score(trials.covs[i]));
      l.push_back(trials.labels[i]);
      correct += (s.back() > 0) == (l.back() > 0) ? 1 : 0;
      if (scores) (*scores)[i] = s.back();
    }
    out.fold_auc.push_back(roc_auc(s, l));
    out.auc += out.fold_auc.back() / static_cast<double>(folds);
  }
  out.accuracy = static_cast<double>(correct) / static_cast<double>(testable.size());
  return out;
}

SelectedClassifier::SelectedClassifier(
    std::vector<std::shared_ptr<const TrialClassifier>> candidates, std::size_t folds,
    std::uint64_t seed, std::string name)
    : candidates_(std::move(candidates)), folds_(folds), seed_(seed), name_(std::move(name)) {
  if (candidates_.empty()) throw std::invalid_argument("model selection: no candidate");
}

void SelectedClassifier::fit(const TrialCovariances& train) {
  figures_.clear();
  best_ = 0;
  for (std::size_t c = 0; c < candidates_.size(); ++c) {
    figures_.push_back(cross_validate_trials(*candidates_[c], train, folds_, seed_));
    if (figures_[c].auc > figures_[best_].auc) best_ = c;
  }
  chosen_ = candidates_[best_]->clone();
  chosen_->fit(train);
}

std::string SelectedClassifier::describe() const {
  if (!chosen_) return name();
  char buf[200];
  const auto& f = figures_[best_];
  std::snprintf(buf, sizeof buf, "%s: CV AUC %.3f, accuracy %.3f%s", chosen_->describe().c_str(),
                f.auc, f.accuracy, f.auc < 0.6 ? " (no candidate decodes this user reliably)" : "");
  return buf;
}

}  // namespace mindstep::decoder
