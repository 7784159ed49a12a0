#include "decoder/node/calibration_training.h"

#include <chrono>

#include "decoder/trial_trainer.h"

namespace mindstep::decoder {

std::string to_string(TrainingMethod method) {
  for (const auto& [name, m] : kTrainingMethods.names) {
    if (m == method) return name;
  }
  return "unknown";
}

CalibrationOutcome train_calibration(const std::vector<eeg::Recording>& calibration,
                                     const NodeTrainingConfig& config) {
  const auto t0 = std::chrono::steady_clock::now();
  CalibrationOutcome out;
  out.method = to_string(config.method);
  if (config.method == TrainingMethod::Paper) {
    out.model = train(calibration, config);
    out.training_accuracy = out.model.training.training_accuracy;
    out.description = "lambda " + std::to_string(out.model.training.lambda) + ", rank " +
                      std::to_string(out.model.training.rank);
  } else {
    TrialTrainerConfig tc;
    tc.method = out.method;
    tc.epochs.labels = config.labels;  // the stream's cue texts ("left"/"right", "T1"/"T2")
    tc.epochs.channels = config.channels;
    tc.covariance_window = config.dataset.covariance_window;
    tc.cv_folds = config.cv_folds;
    tc.centre_on_rest = config.centre_on_rest;
    TrialTraining t = train_trial_decoder(calibration, tc, {}, config.stop);
    out.model = std::move(t.model);
    out.description = std::move(t.description);
    out.cross_validated = t.calibration_cv.auc > 0;
    out.cv_auc = t.calibration_cv.auc;
    out.cv_accuracy = t.calibration_cv.accuracy;
  }
  out.chosen = out.model.method;
  out.training_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace mindstep::decoder
