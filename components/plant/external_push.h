#pragma once
// External pushes on the simulated robot: a schedule of constant forces, each applied to a point of
// one link during a time window (the Simbody force element that applies them:
// plant/external_push_force.h). What a push test needs (a known impulse on a known body), not a
// general disturbance model.

#include <Eigen/Core>
#include <string>
#include <vector>

namespace mindstep::plant {

/// One push: a constant world-frame force on a point fixed to a link, during [start_s, start_s +
/// duration_s) of simulated time (time since the plant's reset). The plant applies it during the
/// steps whose start time falls inside the window, with the window's ends rounded to whole steps,
/// so the impulse delivered is exactly force_n · (steps · h) = impulse() when start_s and
/// duration_s are multiples of the step.
struct ExternalPush {
  std::string link;                                   ///< URDF link name
  double start_s = 0.0;                               ///< s, >= 0
  double duration_s = 0.0;                            ///< s, >= 0 (0: no effect)
  Eigen::Vector3d force_n = Eigen::Vector3d::Zero();  ///< N, world frame
  Eigen::Vector3d point_m = Eigen::Vector3d::Zero();  ///< m, in the link frame

  /// Nominal impulse force_n · duration_s, N·s.
  Eigen::Vector3d impulse() const { return force_n * duration_s; }
  /// Throws std::invalid_argument naming `where` (e.g. "pushes[2]"), the field and the value for a
  /// negative or non-finite time, a non-finite force or point, or an empty link name. Does not
  /// check the link against a robot (validate_pushes does).
  void validate(const std::string& where) const;
};

/// Validates every push (ExternalPush::validate with "pushes[i]") and checks that its link is one
/// of `link_names`; an unknown link is an error naming it and listing the valid ones.
void validate_pushes(const std::vector<ExternalPush>& pushes,
                     const std::vector<std::string>& link_names, const std::string& robot_name);

}  // namespace mindstep::plant
