#pragma once
// Independent QP solvers used only to cross-check the Goldfarb–Idnani solver: they share no code
// and no algorithm with it.

#include <Eigen/Core>
#include <optional>

#include "qp_test_problems.h"

namespace mindstep::qp::test {

/// Exhaustive search over active sets: for every admissible set of active one-sided constraints
/// (at most n − m_eq of them, never both sides of one row) solves the equality-constrained KKT
/// system with a full-pivoting LU and keeps the best point that is primal and dual feasible.
/// Exponential in the number of constraints: only for small problems (≤ ~16 one-sided sides).
/// Returns nothing when no candidate is feasible (the problem is infeasible).
std::optional<Eigen::VectorXd> solve_by_enumeration(const DenseQp& qp);

/// Primal-dual interior-point method (Mehrotra predictor-corrector) on the problem with every
/// finite side of every row and bound as a one-sided constraint G x ≥ h. Dense Newton steps on the
/// reduced KKT system. Iterates until the scaled residual is below `tolerance` or stops improving
/// (round-off), and returns the best iterate if its residual is below `acceptable`; nothing
/// otherwise. The returned x is polished on the active set the iterate identifies when that
/// gives a primal-dual feasible point (see the .cc).
struct InteriorPointSolution {
  Eigen::VectorXd x;
  int iterations = 0;
  double residual = 0.0;  ///< largest of the scaled primal, dual and complementarity residuals
  bool polished = false;  ///< x was refined by solving the KKT system of the identified active set
};
std::optional<InteriorPointSolution> solve_by_interior_point(const DenseQp& qp,
                                                             double tolerance = 1e-14,
                                                             double acceptable = 1e-9,
                                                             int max_iterations = 200);

}  // namespace mindstep::qp::test
