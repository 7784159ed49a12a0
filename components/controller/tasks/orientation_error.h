#pragma once
// The orientation error the QP's orientation tasks feed back: a rotation vector, so that a PD on
// it turns the frame about the shortest axis.

#include <Eigen/Core>

namespace mindstep::controller {

/// Rotation vector (angle · axis, world, rad, angle in [0, π]) taking `current` to `target`:
/// the one of R_target R_currentᵀ.
Eigen::Vector3d orientation_error(const Eigen::Matrix3d& target, const Eigen::Matrix3d& current);

}  // namespace mindstep::controller
