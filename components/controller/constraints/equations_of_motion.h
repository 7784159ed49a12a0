#pragma once
// The floating-base equations of motion M nudot + h = Σ_c J_cᵀ Γ_c s w_c + [0; τ] in the
// whole-body QP (formulation in whole_body_qp.h): the 6 unactuated base rows are equalities on x;
// the joint rows are not constraints but define the torques once x is solved.

#include <Eigen/Core>

#include "controller/whole_body_qp_problem.h"

namespace mindstep::controller {

class EquationsOfMotion {
 public:
  /// Rows 0..5 of qp.A_eq / qp.b_eq: M_b nudot − (Σ JᵀΓ s)_b w = −h_b. `generalized_forces`:
  /// Σ_c J_cᵀ Γ_c s (ContactConstraints). No allocation.
  static void assemble_base_rows(const QpLayout& layout, const RobotDynamics& dynamics,
                                 const Eigen::MatrixXd& generalized_forces, QpStorage& qp);

  /// τ = M_j nudot + h_j − (Σ JᵀΓ s)_j w from the solution x = [nudot, w], N·m, actuated order,
  /// into `torque` (n). No allocation.
  static void joint_torques(const QpLayout& layout, const RobotDynamics& dynamics,
                            const Eigen::MatrixXd& generalized_forces,
                            const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::VectorXd& torque);
};

}  // namespace mindstep::controller
