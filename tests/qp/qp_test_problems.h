#pragma once
// Owning QP instances for the tests: seeded random generators of feasible problems and the KKT
// residuals of a candidate primal-dual pair, computed independently of the solver.

#include <Eigen/Core>
#include <random>

#include "qp/qp_types.h"

namespace mindstep::qp::test {

/// min ½xᵀHx + gᵀx  s.t.  A_eq x = b_eq, c_lower ≤ C x ≤ c_upper, x_lower ≤ x ≤ x_upper.
struct DenseQp {
  Eigen::MatrixXd H;
  Eigen::VectorXd g;
  Eigen::MatrixXd A_eq;
  Eigen::VectorXd b_eq;
  Eigen::MatrixXd C;
  Eigen::VectorXd c_lower;
  Eigen::VectorXd c_upper;
  Eigen::VectorXd x_lower;  ///< empty when the problem has no simple bounds
  Eigen::VectorXd x_upper;
  Eigen::VectorXd feasible_point;  ///< a point satisfying all constraints, when known

  int n() const { return static_cast<int>(H.rows()); }
  QpProblem view() const;
  double objective(const Eigen::VectorXd& x) const;
};

/// A problem with only an objective; constraint blocks get zero rows and n columns.
DenseQp unconstrained_qp(const Eigen::MatrixXd& H, const Eigen::VectorXd& g);

/// Appends one row to C with bounds [lower, upper].
void add_inequality(DenseQp* qp, const Eigen::RowVectorXd& row, double lower, double upper);
/// Appends one row to A_eq with right-hand side b.
void add_equality(DenseQp* qp, const Eigen::RowVectorXd& row, double b);

/// Shape of a random problem.
struct RandomQpShape {
  int n = 4;
  int m_eq = 0;
  int m_in = 4;
  bool bounds = false;
  /// The unconstrained minimum is x0 + target_offset·N(0, I), x0 the feasible point: larger →
  /// more constraints active at the optimum.
  double target_offset = 1.0;
  double hessian_ridge = 0.1;           ///< H = MᵀM/n + ridge·I
  double zero_slack_probability = 0.1;  ///< rows that pass exactly through the feasible x0
  double max_slack = 2.0;               ///< other rows leave x0 a slack uniform in [0, max_slack]
};

/// A random strictly convex QP that is feasible by construction (a random x0 satisfies every
/// constraint). Rows are a mix of lower-only, upper-only and two-sided ones.
DenseQp random_feasible_qp(std::mt19937& rng, const RandomQpShape& shape);

/// Worst violations of the optimality conditions at (x, λ) with the solver's sign convention
/// H x + g − A_eqᵀλ_eq − Cᵀλ_in − λ_bound = 0, λ_in ≥ 0 at a lower side, ≤ 0 at an upper side.
struct KktResiduals {
  double stationarity = 0.0;     ///< ‖H x + g − Aᵀλ‖∞
  double primal = 0.0;           ///< largest constraint violation
  double dual = 0.0;             ///< largest multiplier of the wrong sign (for the side it sits on)
  double complementarity = 0.0;  ///< largest |λ_i| × distance to the side its sign refers to
};
KktResiduals kkt_residuals(const DenseQp& qp, const Eigen::VectorXd& x,
                           const Eigen::VectorXd& lambda_eq, const Eigen::VectorXd& lambda_in,
                           const Eigen::VectorXd& lambda_bound);

}  // namespace mindstep::qp::test
