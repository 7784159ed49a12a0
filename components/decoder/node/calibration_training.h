#pragma once
// The decoder process's calibration (mode calibrate_then_online): which trainer turns the
// recorded calibration into the online model, and what the session keeps of it (the method
// chosen, its calibration CV AUC and accuracy, the training time) for the log and the run
// summary. `paper` is the eq. 4-5 trainer on decoder.training's own settings; every other method
// is a selectable decoder on [0, 3] s epochs at 8-32 Hz (trial_trainer.h), as `train --method`.
// DDS-free.

#include <string>
#include <vector>

#include "common/config_archive.h"
#include "decoder/decoder_model.h"
#include "decoder/trainer.h"
#include "eeg/recording.h"

namespace mindstep::decoder {

enum class TrainingMethod { Paper, PaperLiteral, PaperWhitened, CspLda, SelectedOnline };

inline const common::Choices<TrainingMethod> kTrainingMethods{
    {{"paper", TrainingMethod::Paper},
     {"paper-literal", TrainingMethod::PaperLiteral},
     {"paper-whitened", TrainingMethod::PaperWhitened},
     {"csp-lda", TrainingMethod::CspLda},
     {"selected-online", TrainingMethod::SelectedOnline}}};

/// The name as kTrainingMethods spells it.
std::string to_string(TrainingMethod method);

/// `decoder.training`: the eq. 4-5 trainer's settings plus the method. The default method is the
/// per-user selection over the decoders with an online form (README, "Decoder on real EEG").
struct NodeTrainingConfig : TrainerConfig {
  TrainingMethod method = TrainingMethod::SelectedOnline;
  /// Folds of the calibration CV of a method that does not select (paper-literal,
  /// paper-whitened, csp-lda); selected-online reports its selection CV. Not a key.
  std::size_t cv_folds = 5;
  /// Epoch methods: centre the bias on the calibration's rest (TrialTrainerConfig).
  bool centre_on_rest = true;

  NodeTrainingConfig() = default;
  explicit NodeTrainingConfig(TrainerConfig t) : TrainerConfig(std::move(t)) {}
};

struct CalibrationOutcome {
  DecoderModel model;
  std::string method;       ///< as configured ("selected-online")
  std::string chosen;       ///< the model's method ("csp-lda" when selected-online chose it)
  std::string description;  ///< what the fit chose (lambda, candidate and CV AUC)
  bool cross_validated = false;
  double cv_auc = 0.0;             ///< calibration CV, mean of the per-fold AUC (0: not validated)
  double cv_accuracy = 0.0;        ///< calibration CV accuracy (0: not validated)
  double training_accuracy = 0.0;  ///< paper only: sample-wise accuracy on the training pairs
  double training_s = 0.0;         ///< wall time of the training, s
};

/// Trains the online model from the calibration recordings. Throws std::invalid_argument for
/// missing classes or channels (the trainers' messages), StopRequested on a stop.
CalibrationOutcome train_calibration(const std::vector<eeg::Recording>& calibration,
                                     const NodeTrainingConfig& config);

}  // namespace mindstep::decoder
