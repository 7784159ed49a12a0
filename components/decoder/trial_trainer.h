#pragma once
// Training of the selectable decoders from calibration recordings, into a model the online
// decoder runs (decoder_model.h): fixed epochs after each cue (trial_epochs.h), a trial
// classifier fitted on them (with its own inner cross-validation), and its export to the online
// form of eq. 3 (covariance-logit: paper-literal, paper-whitened) or CSP + LDA. `selected-online`
// cross-validates the exportable candidates on the calibration and keeps the best.

#include <cstdint>
#include <string>
#include <vector>

#include "decoder/decoder_model.h"
#include "decoder/model_selection.h"
#include "decoder/trial_epochs.h"

namespace mindstep::decoder {

struct TrialTrainerConfig {
  std::string method = "selected-online";
  EpochConfig epochs;
  double covariance_window = 128.0;  ///< N of eq. 6 for the online recursion
  /// Folds of a calibration CV of a method that does not cross-validate itself (all but
  /// selected-online, whose selection CV is reported instead), so a session can say whether the
  /// user's model works; 0: none (the figures stay 0). Costs `cv_folds` more fits.
  std::size_t cv_folds = 0;
  std::uint64_t cv_seed = 42;
  /// Subtract the median online logit at rest in the calibration from b (rest_centring.h), so
  /// that a resting user sends no commands either way; the CV figures (AUCs) do not change.
  bool centre_on_rest = true;
};

/// The methods train_trial_decoder accepts (those with an online form).
const std::vector<std::string>& exportable_methods();

struct TrialTraining {
  DecoderModel model;
  std::string description;  ///< what the fit chose (lambda, selected candidate and its CV AUC)
  /// Calibration CV of the method (selected-online: of the chosen candidate, from the selection);
  /// all 0 when not cross-validated.
  CvFigures calibration_cv;
};

/// Throws std::invalid_argument for a method without an online form, missing classes or channels.
/// Trials of `train_only` recordings (e.g. executed movements) are added to the calibration.
TrialTraining train_trial_decoder(const std::vector<eeg::Recording>& calibration,
                                  const TrialTrainerConfig& config,
                                  const std::vector<eeg::Recording>& train_only = {},
                                  const StopCheck& stop = {});

}  // namespace mindstep::decoder
