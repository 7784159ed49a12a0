#pragma once
// Spatial filtering of the decoder (paper §4): small surface Laplacian followed by common-average
// subtraction, applied as one matrix that also picks the model's channels out of a stream.

#include <Eigen/Core>
#include <cstddef>
#include <string>
#include <vector>

namespace mindstep::decoder {

struct SpatialFilterConfig {
  bool laplacian = true;       ///< x_i - mean of its montage neighbours
  std::size_t neighbours = 4;  ///< k nearest electrodes (eeg::Montage::neighbours)
  double max_angle_rad = 0.6;  ///< farthest neighbour allowed, great-circle radians
  bool common_average = true;  ///< then subtract the mean over the channels
};

/// Matches required channels (canonical 10-10 labels, the model's order) against a stream's raw
/// labels by canonical spelling. Returns, for each required channel, its column in the stream.
/// Throws std::invalid_argument listing every required channel the stream lacks (and the stream's
/// labels), or naming a label the stream holds twice.
std::vector<std::size_t> match_channels(const std::vector<std::string>& required,
                                        const std::vector<std::string>& stream_labels);

/// The n x n spatial filter over channels `labels` (canonical, all known 10-10 electrodes):
/// S = (I - 11^T/n) (I - A) with A_ij = 1/|nb(i)| for the montage neighbours nb(i). An electrode
/// without any neighbour within max_angle_rad keeps its own signal in the Laplacian stage.
/// Throws std::invalid_argument for unknown labels or invalid neighbour settings.
Eigen::MatrixXd spatial_filter_matrix(const SpatialFilterConfig& config,
                                      const std::vector<std::string>& labels);

/// Applies S to one sample of the model's channels; the channel picking is done by the caller
/// through match_channels (see Preprocessor).
class SpatialFilter {
 public:
  SpatialFilter(const SpatialFilterConfig& config, const std::vector<std::string>& labels);

  /// y = S x; x and y have size() values and must not alias. Called at 128 Hz; no allocation.
  void apply(const double* x, double* y) const;

  const Eigen::MatrixXd& matrix() const { return matrix_; }
  std::size_t size() const { return static_cast<std::size_t>(matrix_.rows()); }

 private:
  Eigen::MatrixXd matrix_;
};

}  // namespace mindstep::decoder
