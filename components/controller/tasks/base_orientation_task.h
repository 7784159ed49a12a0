#pragma once
// The base orientation task of the whole-body QP (formulation in whole_body_qp.h): the base's
// angular acceleration (world frame) toward a PD on the posture's base orientation,
//   ω̇ = k_p e − k_d ω,  e the rotation vector taking the base's orientation to the target's,
// weighted by w. Keeps the trunk upright.

#include <Eigen/Core>

#include "controller/whole_body_qp_problem.h"
#include "dynamics/floating_base_state.h"

namespace mindstep::controller {

class BaseOrientationTask {
 public:
  /// `weight`: w ≥ 0; `kp`: 1/s²; `kd`: 1/s.
  BaseOrientationTask(double weight, double kp, double kd) : weight_(weight), kp_(kp), kd_(kd) {}

  /// Adds the task to qp.H and qp.g (base angular rows 3..5) and returns |e|, rad.
  /// `target`: world rotation of the base. No allocation.
  double add(const QpLayout& layout, const dynamics::FloatingBaseState& state,
             const Eigen::Matrix3d& target, QpStorage& qp) const;

 private:
  double weight_;
  double kp_;
  double kd_;
};

}  // namespace mindstep::controller
