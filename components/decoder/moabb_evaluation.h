#pragma once
// The MOABB within-session protocol on one subject's recordings: fixed epochs (trial_epochs.h),
// stratified shuffled k-fold CV within the subject, score = mean over the folds of the ROC AUC
// within each test fold, every decoder on exactly the same trials and folds.

#include <cstdint>
#include <string>
#include <vector>

#include "decoder/model_selection.h"
#include "decoder/trial_epochs.h"

namespace mindstep::decoder {

struct MoabbConfig {
  EpochConfig epochs;
  std::size_t folds = 5;
  std::uint64_t seed = 42;
  std::vector<std::string> decoders = {"paper-literal", "paper-tangent", "ts-lr", "csp-lda",
                                       "selected"};
};

struct MoabbDecoderResult {
  std::string decoder;
  CvFigures figures;
  double seconds = 0.0;  ///< wall time of the whole CV (training and scoring)
};

struct MoabbResult {
  std::size_t trials = 0, plus = 0, minus = 0, cues = 0, dropped = 0;
  std::size_t train_only_trials = 0;
  double delay_s = 0.0;  ///< epoch shift for the causal chain's delay
  std::vector<MoabbDecoderResult> decoders;
};

/// Throws std::invalid_argument for unknown decoders or too few trials. The cued trials of
/// `train_only` recordings (e.g. the executed-movement runs of the same session) join every
/// training fold and are never tested.
MoabbResult evaluate_moabb(const std::vector<eeg::Recording>& recordings, const MoabbConfig& config,
                           const StopCheck& stop = {},
                           const std::vector<eeg::Recording>& train_only = {});

}  // namespace mindstep::decoder
