#include "decoder/trial_classifier.h"

#include <stdexcept>
#include <string>

namespace mindstep::decoder {

TrialCovariances TrialCovariances::subset(const std::vector<std::size_t>& index) const {
  TrialCovariances out;
  out.n_samples = n_samples;
  for (const std::size_t i : index) {
    out.covs.push_back(covs.at(i));
    out.labels.push_back(labels.at(i));
    if (!train_only.empty()) out.train_only.push_back(train_only.at(i));
  }
  return out;
}

void TrialCovariances::append_train_only(const TrialCovariances& other) {
  train_only.resize(covs.size(), 0);
  for (std::size_t i = 0; i < other.size(); ++i) {
    covs.push_back(other.covs[i]);
    labels.push_back(other.labels[i]);
    train_only.push_back(1);
  }
}

void check_trials(const TrialCovariances& t, const char* who) {
  if (t.covs.size() != t.labels.size()) {
    throw std::invalid_argument(std::string(who) + ": " + std::to_string(t.covs.size()) +
                                " covariances but " + std::to_string(t.labels.size()) + " labels");
  }
  std::size_t plus = 0, minus = 0;
  for (const int l : t.labels) {
    if (l == 1) {
      ++plus;
    } else if (l == -1) {
      ++minus;
    } else {
      throw std::invalid_argument(std::string(who) + ": label " + std::to_string(l) +
                                  ", expected +1 or -1");
    }
  }
  if (plus == 0 || minus == 0) {
    throw std::invalid_argument(std::string(who) + ": need trials of both classes, got " +
                                std::to_string(plus) + " + and " + std::to_string(minus) + " -");
  }
}

}  // namespace mindstep::decoder
