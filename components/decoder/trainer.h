#pragma once
// Training of the decoder (paper eq. 4-5): logistic regression on the covariance matrices C_t of
// a calibration session with the spectral l1 (nuclear-norm) penalty on W, solved by accelerated
// proximal gradient (FISTA) with eigenvalue soft-thresholding of the symmetric W.

#include <Eigen/Core>
#include <cstddef>
#include <string>
#include <vector>

#include "decoder/calibration_trials.h"
#include "decoder/covariance_dataset.h"
#include "decoder/decoder_model.h"
#include "decoder/preprocessor.h"
#include "eeg/recording.h"

namespace mindstep::decoder {

struct SolverConfig {
  std::size_t max_iterations = 1000;
  /// Stops when |x_{k+1} - x_k| <= tolerance * max(|x_{k+1}|, 1e-12), x = (svec W, b).
  double tolerance = 1e-5;
  /// Or when the gradient mapping L |x - prox_{lambda/L}(x - grad/L)| (zero exactly at the
  /// optimum, checked every 10 iterations) falls below this fraction of its value at the start.
  double optimality_tolerance = 1e-3;
};

struct SolverResult {
  Eigen::MatrixXd w;  ///< symmetric n x n, per unit of the (scaled) features
  double b = 0.0;
  std::size_t iterations = 0;
  double objective = 0.0;  ///< value of the weighted eq. 4 at (w, b)
  bool converged = false;
};

/// Minimises J(W, b) = sum_t weight_t ln(1 + exp(-k_t a_t)) + lambda |W|_*, with
/// a_t = <features_t, svec W> / feature_scale + b, over symmetric W (b is not penalised).
/// features: one svec row per sample (symmetric_features.h); labels k_t in {-1, +1}; weights > 0.
/// Backtracking on the Lipschitz constant, adaptive momentum restart when J increases; stops on
/// the relative step or the gradient-mapping criterion of SolverConfig. Throws
/// std::invalid_argument on inconsistent sizes, labels or a negative lambda.
/// `warm_start` (a solution for a nearby lambda, same n) starts the iteration there instead of at
/// W = 0 and the prior bias: along a decreasing lambda path each solve then needs few steps.
SolverResult solve_spectral_logistic(const Eigen::Ref<const Eigen::MatrixXd>& features,
                                     const Eigen::VectorXd& labels, const Eigen::VectorXd& weights,
                                     std::size_t n, double lambda, double feature_scale,
                                     const SolverConfig& config = {}, const StopCheck& stop = {},
                                     const SolverResult* warm_start = nullptr);

struct TrainerConfig {
  /// Canonical labels to decode from; empty: every channel of the first calibration recording
  /// that is a 10-10 electrode, in its order.
  std::vector<std::string> channels;
  PreprocessingConfig preprocessing;
  DatasetConfig dataset;
  CalibrationLabels labels;
  /// lambda of eq. 4. Normalisation: each kept pair (C_t, k_t) enters the loss with weight
  /// sample_stride / N, so the loss counts effectively independent covariance estimates (the
  /// labelled time divided by the time constant N / 128 s of eq. 6) rather than raw 128-Hz steps.
  /// Then lambda means the same whatever the stride or N, and with features scaled to unit mean
  /// channel variance its useful range does not depend on the amplifier's units. Default: the
  /// paper's value.
  double lambda = 14.0;
  SolverConfig solver;
  /// Not a configuration key: polled by preprocessing, dataset and solver (throws StopRequested).
  StopCheck stop;
};

/// Throws std::invalid_argument naming the field.
void validate(const TrainerConfig& config);

/// The feature scale of a set of sample rows: mean over rows of tr(C) / n (mean channel variance).
double feature_scale_of(const Eigen::Ref<const Eigen::MatrixXd>& samples, std::size_t n);

/// Trains on the given trials of a dataset (all when `trials` is empty): feature scale from those
/// trials only, eq. 4 on their sample rows. Fills the model but not training.source_files.
DecoderModel train_on_dataset(const CovarianceDataset& dataset,
                              const std::vector<std::size_t>& trials, const TrainerConfig& config);

/// The channel list train() uses for a recording set (see TrainerConfig::channels).
std::vector<std::string> training_channels(const std::vector<eeg::Recording>& calibration,
                                           const TrainerConfig& config);

/// Calibration recordings made ready for eq. 4: the online preprocessing of each recording and
/// the (C_t, k_t) dataset of their cued trials. Shared by train() and cross-validation.
struct CalibrationData {
  std::vector<PreprocessedSignal> signals;  ///< one per recording
  CovarianceDataset dataset;
};
/// Validates the config, picks the channels, preprocesses, extracts trials and builds the dataset.
CalibrationData prepare_calibration(const std::vector<eeg::Recording>& calibration,
                                    const TrainerConfig& config);

/// Whole training from calibration recordings: cue annotations -> trials, the online
/// preprocessing and recursion -> (C_t, k_t), eq. 4. Throws std::invalid_argument if there are no
/// trials of either class or the recordings lack channels.
DecoderModel train(const std::vector<eeg::Recording>& calibration, const TrainerConfig& config);

}  // namespace mindstep::decoder
