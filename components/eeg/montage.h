#pragma once
// Electrode labels and positions of the international 10-10 system, and the electrode set
// (montage) of a recording with the neighbourhoods a surface Laplacian needs.

#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace mindstep::eeg {

/// The 10-10 spelling of a raw channel label: strips the padding that EDF writers add ('.', spaces,
/// an "EEG " prefix, a "-REF" suffix), fixes capitalisation ("Fc5." -> "FC5", "Fcz." -> "FCz",
/// "Fp1." -> "Fp1", "Afz." -> "AFz", " t9 " -> "T9") and maps the old 10-20 names
/// T3/T4/T5/T6 to T7/T8/P7/P8. A label that is not a 10-10 electrode (e.g. "Status", "EXG1") is
/// returned trimmed of padding but otherwise unchanged.
std::string canonical_label(std::string_view raw);

/// Position of a 10-10 electrode on the unit sphere, head frame: x towards the right ear (T8),
/// y towards the nasion, z up through the vertex (Cz = (0,0,1)); the equator (z = 0) passes through
/// Nz, T9, T10 and Iz. Built from the idealized spherical 10-10 construction (midline and coronal
/// arcs in 10 % steps of 18 deg, intermediate electrodes equally spaced on the arc through X7, Xz,
/// X8). Accepts a canonical label (raw labels are canonicalized first); nullopt if unknown.
std::optional<Eigen::Vector3d> position_10_10(std::string_view canonical);

/// All labels position_10_10() knows, in a fixed order (midline, then left/right rows).
const std::vector<std::string>& known_10_10_labels();

/// The 64 canonical labels of the PhysioNet eegmmidb (BCI2000) recordings, in file order.
const std::vector<std::string>& physionet64_labels();

/// An ordered set of 10-10 electrodes with their positions (unit sphere, head frame as above).
class Montage {
 public:
  /// Labels are canonicalized; throws std::invalid_argument naming the first label that is not a
  /// known 10-10 electrode, and on duplicates or an empty list.
  explicit Montage(std::vector<std::string> canonical_labels);

  std::size_t size() const { return labels_.size(); }
  const std::string& label(std::size_t i) const;         ///< throws std::out_of_range
  const Eigen::Vector3d& position(std::size_t i) const;  ///< unit vector; throws std::out_of_range
  const std::vector<std::string>& labels() const { return labels_; }

  /// Index of a label (canonicalized first), nullopt if the montage does not hold it.
  std::optional<std::size_t> index_of(std::string_view label) const;

  /// Great-circle angle between electrodes i and j, radians.
  double angle(std::size_t i, std::size_t j) const;

  /// Neighbours for a small surface Laplacian: for each electrode, the k nearest other electrodes
  /// by great-circle angle, nearest first, keeping only those at most max_angle_rad away (so an
  /// edge electrode may get fewer than k). Throws std::invalid_argument if k == 0 or
  /// max_angle_rad <= 0.
  std::vector<std::vector<std::size_t>> neighbours(std::size_t k = 4,
                                                   double max_angle_rad = 0.6) const;

 private:
  std::vector<std::string> labels_;
  std::vector<Eigen::Vector3d> positions_;
};

}  // namespace mindstep::eeg
