#pragma once
// The selectable decoders by name (`evaluate --decoders`, `decoder.training.method`).

#include <memory>
#include <string>
#include <vector>

#include "decoder/trial_classifier.h"

namespace mindstep::decoder {

/// paper-literal, paper-trace, paper-whitened, paper-tangent, ts-lr, csp-lda, mdm, selected,
/// selected-online.
const std::vector<std::string>& decoder_names();

/// Throws std::invalid_argument listing the known names for an unknown one.
std::unique_ptr<TrialClassifier> make_trial_classifier(const std::string& name);

/// The candidates `selected` cross-validates in calibration.
std::vector<std::shared_ptr<const TrialClassifier>> selection_candidates();
/// The candidates of `selected-online`: those with an online form (trial_trainer.h).
std::vector<std::shared_ptr<const TrialClassifier>> online_selection_candidates();

}  // namespace mindstep::decoder
