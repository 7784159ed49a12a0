#pragma once
// The joint posture task of the whole-body QP (formulation in whole_body_qp.h): every joint's
// acceleration toward a PD on the posture's joint target,
//   q̈_j = k_p (q*_j − q_j) − k_d q̇_j,
// weighted by w: adds w to H's joint diagonal and −w (k_p (q* − q) − k_d q̇) to g's joint rows.

#include <Eigen/Core>

#include "controller/whole_body_qp_problem.h"
#include "dynamics/floating_base_state.h"

namespace mindstep::controller {

class PostureTask {
 public:
  /// `weight`: w ≥ 0; `kp`: 1/s²; `kd`: 1/s.
  PostureTask(double weight, double kp, double kd) : weight_(weight), kp_(kp), kd_(kd) {}

  /// Adds the task to qp.H and qp.g. `joint_target`: q*, rad, actuated order. No allocation.
  void add(const QpLayout& layout, const dynamics::FloatingBaseState& state,
           const Eigen::VectorXd& joint_target, QpStorage& qp) const;

 private:
  double weight_;
  double kp_;
  double kd_;
};

}  // namespace mindstep::controller
