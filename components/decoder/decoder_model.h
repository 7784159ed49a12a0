#pragma once
// A trained decoder (paper §4): W and b of eq. 3 with everything needed to reproduce the features
// online (preprocessing, N of eq. 6, feature scale, channel order), plus training metadata; stored
// as YAML.

#include <Eigen/Core>
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "decoder/preprocessor.h"

namespace mindstep::decoder {

struct TrainingMetadata {
  std::string date;                       ///< ISO 8601 UTC of the training
  std::vector<std::string> source_files;  ///< calibration recordings
  double lambda = 0.0;                    ///< eq. 4 (normalisation: see TrainerConfig::lambda)
  std::size_t n_samples = 0;              ///< (C_t, k_t) pairs in eq. 4
  std::size_t n_plus_trials = 0;          ///< calibration trials of class k = +1
  std::size_t n_minus_trials = 0;         ///< calibration trials of class k = -1
  double training_accuracy = 0.0;         ///< sample-wise, sign(a_t) == k_t, on the pairs above
  std::size_t iterations = 0;             ///< FISTA iterations
  std::size_t rank = 0;                   ///< rank of W
  /// Rest centring (rest_centring.h): the median online logit at rest in the calibration, already
  /// subtracted from b, and the outputs it is the median of (0: not centred).
  double rest_logit_median = 0.0;
  std::size_t rest_outputs = 0;
};

/// How a model turns C_t into the logit a_t.
enum class ModelKind {
  kCovarianceLogit,  ///< eq. 3: a_t = tr(W^T C_t) / feature_scale + b (the paper's form)
  kCspLda,           ///< a_t = w . log(diag(F C_t F^T)) + b (CSP filters F, LDA weights w)
};

struct DecoderModel {
  ModelKind kind = ModelKind::kCovarianceLogit;
  /// The training method that made the model (informational: paper, paper-whitened, csp-lda...).
  std::string method = "paper";
  std::vector<std::string> channels;  ///< canonical 10-10 labels, the row/column order of W
  PreprocessingConfig preprocessing;
  double covariance_window = 128.0;  ///< N of eq. 6, steps at preprocessing.output_rate_hz
  /// Features are C_t / feature_scale (uV^2): the mean channel variance over the calibration
  /// samples, so the entries of W are O(1) whatever the amplifier's scale.
  double feature_scale = 1.0;
  Eigen::MatrixXd w;  ///< symmetric, channels x channels, per unit of C/feature_scale
  double b = 0.0;
  /// kCspLda only: filters x channels, and one LDA weight per filter.
  Eigen::MatrixXd csp_filters;
  Eigen::VectorXd lda_weights;
  /// Cross-validated AUC of the method on the calibration (0 when not cross-validated).
  double calibration_cv_auc = 0.0;
  TrainingMetadata training;

  /// a_t for a raw covariance C (uV^2): tr(W^T C) / feature_scale + b, or the CSP + LDA form.
  double logit(const Eigen::MatrixXd& c) const;

  /// Throws std::invalid_argument naming the field: shapes, symmetry, finiteness, ranges.
  void validate() const;
};

/// YAML text of a model (round-trips doubles exactly).
std::string to_yaml(const DecoderModel& model);
/// Parses and validates; unknown or missing keys and wrong shapes are errors naming the key path
/// and `source` (a file name for messages). Throws std::runtime_error.
DecoderModel model_from_yaml(const std::string& text, const std::string& source = "<string>");

/// Writes to_yaml(model) to a file; throws std::runtime_error naming the file on failure.
void save_model(const DecoderModel& model, const std::filesystem::path& file);
/// Reads and validates a model file; throws std::runtime_error naming the file and the field.
DecoderModel load_model(const std::filesystem::path& file);

}  // namespace mindstep::decoder
