#pragma once
// The actuators' torque limits in the whole-body QP (formulation in whole_body_qp.h): with τ
// eliminated through the joint rows of the equations of motion, |τ| ≤ τ_max is n general rows on x,
//   −τ_max − h_j ≤ M_j nudot − (Σ_c J_cᵀ Γ_c s)_j w ≤ τ_max − h_j.

#include <Eigen/Core>
#include <utility>

#include "controller/whole_body_qp_problem.h"

namespace mindstep::controller {

class TorqueLimits {
 public:
  /// `tau_max`: N·m, actuated order, > 0.
  explicit TorqueLimits(Eigen::VectorXd tau_max) : tau_max_(std::move(tau_max)) {}

  /// Rows 0..n−1 of qp.C, qp.c_lower, qp.c_upper. `generalized_forces`: Σ_c J_cᵀ Γ_c s
  /// (ContactConstraints). No allocation.
  void assemble(const QpLayout& layout, const RobotDynamics& dynamics,
                const Eigen::MatrixXd& generalized_forces, QpStorage& qp) const;

  const Eigen::VectorXd& limits() const { return tau_max_; }

 private:
  Eigen::VectorXd tau_max_;
};

}  // namespace mindstep::controller
