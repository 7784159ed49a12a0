#include "decoder/trial_trainer.h"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include "decoder/csp_lda.h"
#include "decoder/decoder_registry.h"
#include "decoder/model_selection.h"
#include "decoder/rest_centring.h"
#include "decoder/spectral_lr.h"

namespace mindstep::decoder {
namespace {

// The online model of a fitted exportable classifier.
void export_model(const TrialClassifier& c, DecoderModel& m) {
  m.method = c.name();
  if (const auto* csp = dynamic_cast<const CspLda*>(&c)) {
    m.kind = ModelKind::kCspLda;
    m.csp_filters = csp->filters();
    m.lda_weights = csp->lda_weights();
    m.b = csp->lda_bias();
    return;
  }
  if (const auto* s = dynamic_cast<const SpectralLr*>(&c)) {
    m.kind = ModelKind::kCovarianceLogit;
    m.w = s->raw_weights();
    m.w = 0.5 * (m.w + m.w.transpose());
    m.b = s->bias();
    m.feature_scale = 1.0;
    return;
  }
  if (const auto* sel = dynamic_cast<const SelectedClassifier*>(&c)) {
    export_model(sel->chosen(), m);
    m.calibration_cv_auc = sel->chosen_figures().auc;
    return;
  }
  throw std::invalid_argument("decoder '" + c.name() + "' has no online form");
}

}  // namespace

const std::vector<std::string>& exportable_methods() {
  static const std::vector<std::string> m = {"paper-literal", "paper-whitened", "csp-lda",
                                             "selected-online"};
  return m;
}

TrialTraining train_trial_decoder(const std::vector<eeg::Recording>& calibration,
                                  const TrialTrainerConfig& config,
                                  const std::vector<eeg::Recording>& train_only,
                                  const StopCheck& stop) {
  const auto& ok = exportable_methods();
  if (std::find(ok.begin(), ok.end(), config.method) == ok.end()) {
    throw std::invalid_argument("train: method '" + config.method +
                                "' has no online form (use paper, paper-literal, "
                                "paper-whitened, csp-lda or selected-online)");
  }
  EpochSet set = epoch_covariances(calibration, config.epochs, stop);
  if (!train_only.empty()) {
    EpochConfig extra = config.epochs;
    extra.channels = set.channels;
    set.trials.append_train_only(epoch_covariances(train_only, extra, stop).trials);
  }
  auto classifier = make_trial_classifier(config.method);
  TrialTraining out;
  const auto* selected = dynamic_cast<const SelectedClassifier*>(classifier.get());
  if (selected == nullptr && config.cv_folds > 0) {
    stop.poll("calibration cross-validation");
    out.calibration_cv =
        cross_validate_trials(*classifier, set.trials, config.cv_folds, config.cv_seed);
  }
  stop.poll("training");
  classifier->fit(set.trials);
  if (selected != nullptr) out.calibration_cv = selected->chosen_figures();
  DecoderModel& m = out.model;
  m.channels = set.channels;
  m.preprocessing = config.epochs.preprocessing;
  m.covariance_window = config.covariance_window;
  export_model(*classifier, m);
  if (out.calibration_cv.auc > 0) m.calibration_cv_auc = out.calibration_cv.auc;
  out.description = classifier->describe();
  std::size_t plus = 0;
  for (const int l : set.trials.labels) plus += l > 0 ? 1 : 0;
  m.training.n_plus_trials = plus;
  m.training.n_minus_trials = set.trials.size() - plus;
  m.training.n_samples = set.trials.size();
  m.validate();
  if (config.centre_on_rest) {
    stop.poll("rest centring");
    const RestLogits rest =
        rest_logits(m, calibration, config.epochs.labels.rest_texts, train_only);
    if (rest.count > 0) {
      m.b -= rest.median;
      m.training.rest_logit_median = rest.median;
      m.training.rest_outputs = rest.count;
      char text[96];
      std::snprintf(text, sizeof text, "; bias centred on rest (median logit %+.3f, %zu outputs)",
                    rest.median, rest.count);
      out.description += text;
    }
  }
  return out;
}

}  // namespace mindstep::decoder
