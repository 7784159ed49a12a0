#pragma once
// Dense strictly convex QP solver: the dual active-set method of Goldfarb & Idnani (1983),
// "A numerically stable dual method for solving strictly convex quadratic programs",
// Math. Programming 27, with warm start from the previous active set. Used by the whole-body
// controller once per control tick.
//
// Method. With H = L Lᵀ and N the matrix whose columns are the normals of the q active
// constraints, the solver keeps J = L⁻ᵀ Q and an upper-triangular R such that Jᵀ N = [R; 0]
// (Q orthogonal). J₁ (first q columns) and R give the multipliers, J₂ (the rest) spans the
// H-metric null space of the active normals. Adding a constraint applies one Householder
// reflection to J₂; dropping one restores R's triangularity with Givens rotations; both are
// orthogonal, so J stays as well conditioned as L⁻ᵀ. Equalities are added first; every
// inequality row l ≤ c x ≤ u is one constraint whose active side (lower or upper) is recorded, so
// two-sided rows are never duplicated. Starting from the unconstrained minimum, the method adds
// the most violated constraint (violation measured as a distance in x, i.e. divided by the row
// norm) and, while doing so, drops active inequalities whose multiplier would turn negative; the
// multipliers stay dual feasible throughout, and the objective increases monotonically.
//
// Warm start. The active inequalities/bounds of the last optimal solve are re-added first
// (skipping those that no longer exist, are now unbounded on that side or are linearly dependent);
// the minimiser on that manifold is computed in closed form and seeded constraints with negative
// multipliers are dropped, most negative first, until the pair (x, active set) is dual feasible.
// The dual method then continues from there; for slowly varying problems few steps remain.
//
// Tolerances (QpSettings):
// - feasibility_tolerance: a constraint counts as satisfied when its violation divided by the
//   Euclidean norm of its row (a distance in the units of x) is at most this; the same test
//   decides whether a linearly dependent equality is consistent and whether 0 ∈ [l, u] for an
//   all-zero row. Scale the variables to O(1) for it to be meaningful.
// - dependence_tolerance: a constraint normal n is linearly dependent on the active ones when the
//   part of L⁻¹n orthogonal to the active normals (in that metric) has norm ≤ this × ‖L⁻¹n‖.
//   Dependent equalities are skipped (after the consistency check); a dependent inequality being
//   added makes a pure dual step that drops an active inequality, or proves infeasibility.
// - positive_definite_tolerance: H is declared not positive definite when a Cholesky pivot is
//   ≤ this × the largest diagonal entry of H (or not finite).
// Weakly active constraints (zero multiplier) are handled by the ratio test: a step may have zero
// length, in which case it drops the weakly active constraint and counts as an iteration.

#include <Eigen/Core>
#include <vector>

#include "qp/qp_types.h"

namespace mindstep::qp {

/// Maximum problem sizes; the solver's workspace is allocated for them once, at construction.
struct QpDimensions {
  int num_variables = 0;     ///< n (exact: every problem must have n variables)
  int max_equalities = 0;    ///< upper bound on rows of A_eq
  int max_inequalities = 0;  ///< upper bound on rows of C
};

/// Solver settings (plain data; the controller maps its YAML onto it).
struct QpSettings {
  /// Limit on dual active-set steps (additions and drops of inequalities) per solve.
  int max_iterations = 1000;
  /// See the file comment; distance units of x.
  double feasibility_tolerance = 1e-9;
  /// See the file comment; dimensionless.
  double dependence_tolerance = 1e-10;
  /// See the file comment; dimensionless.
  double positive_definite_tolerance = 1e-14;
  /// Re-add the previous optimal active set before the dual iterations.
  bool warm_start = true;
  /// Reuse the Cholesky factor (and L⁻ᵀ) of the previous solve when H is bitwise unchanged; the
  /// comparison costs n² reads, against n³/3 flops for a factorisation.
  bool reuse_factorization = true;
};

/// Throws std::invalid_argument naming the field and value when dims or settings are unusable.
void validate(const QpDimensions& dims, const QpSettings& settings);

/// Solution and diagnostics of the last solve. Multiplier signs follow the Lagrangian
///   H x + g − A_eqᵀ λ_eq − Cᵀ λ_in − λ_bound = 0,
/// so λ_in,i ≥ 0 when row i is active at its lower bound, ≤ 0 at its upper bound, 0 if inactive
/// (likewise λ_bound); λ_eq has free sign.
class QpResult {
 public:
  QpStatus status() const { return status_; }
  bool optimal() const { return status_ == QpStatus::kOptimal; }
  /// Solution (n). Meaningful for kOptimal; for kInfeasible / kMaxIterations it is the last
  /// iterate.
  const Eigen::VectorXd& x() const { return x_; }
  /// ½ xᵀHx + gᵀx at x().
  double objective() const { return objective_; }
  /// Dual active-set steps taken (additions and drops of inequalities/bounds, including
  /// zero-length ones); equality additions and warm-start seeding are not counted.
  int iterations() const { return iterations_; }
  /// Previous active constraints re-added by the warm start and kept after the dual-feasibility
  /// pruning.
  int warm_start_kept() const { return warm_start_kept_; }
  /// Whether the Cholesky factor of the previous solve was reused.
  bool factorization_reused() const { return factorization_reused_; }
  /// Multipliers (see the class comment): m_eq, m_in and n entries (n only if bounds were given,
  /// otherwise 0) of the last problem.
  Eigen::VectorBlock<const Eigen::VectorXd> lambda_eq() const { return lambda_eq_.head(m_eq_); }
  Eigen::VectorBlock<const Eigen::VectorXd> lambda_in() const { return lambda_in_.head(m_in_); }
  Eigen::VectorBlock<const Eigen::VectorXd> lambda_bound() const {
    return lambda_bound_.head(m_bound_);
  }
  /// Active constraints at x() (equalities first, then in order of addition); linearly dependent
  /// equalities that were skipped are not listed.
  const std::vector<ConstraintRef>& active_set() const { return active_set_; }
  /// For kInfeasible: the constraint the method was trying to satisfy; kNone otherwise.
  const ConstraintRef& blocking_constraint() const { return blocking_; }
  /// Human-readable detail for every status other than kOptimal (empty for kOptimal).
  std::string_view message() const { return message_.view(); }

 private:
  friend class DenseQpSolver;

  QpStatus status_ = QpStatus::kInvalidInput;
  Eigen::VectorXd x_;
  double objective_ = 0.0;
  int iterations_ = 0;
  int warm_start_kept_ = 0;
  bool factorization_reused_ = false;
  int m_eq_ = 0;
  int m_in_ = 0;
  int m_bound_ = 0;
  Eigen::VectorXd lambda_eq_;
  Eigen::VectorXd lambda_in_;
  Eigen::VectorXd lambda_bound_;
  std::vector<ConstraintRef> active_set_;
  ConstraintRef blocking_;
  QpMessage message_;
};

/// Goldfarb–Idnani dual active-set solver with a workspace sized at construction.
class DenseQpSolver {
 public:
  /// Allocates the workspace for dims; throws std::invalid_argument (see validate()).
  explicit DenseQpSolver(const QpDimensions& dims, const QpSettings& settings = {});

  /// Solves one QP. Real-time contract: called once per control tick (≈ 200 Hz–1 kHz); performs
  /// no heap allocation and no blocking for any input whose sizes fit the dimensions given at
  /// construction, including erroneous inputs (reported through the status, never thrown).
  /// The returned reference stays valid until the next solve().
  const QpResult& solve(const QpProblem& problem);

  /// Forgets the previous active set: the next solve starts cold.
  void reset_warm_start();
  /// Forces the next solve to refactorise H.
  void invalidate_factorization();

  const QpResult& result() const { return result_; }
  const QpDimensions& dimensions() const { return dims_; }
  const QpSettings& settings() const { return settings_; }

 private:
  // A constraint in the solver's own sign convention: nᵀx ≥ b (or = b for equalities), where
  // n = +row, b = lower for a lower side and n = −row, b = −upper for an upper side.
  struct Active {
    ConstraintKind kind;
    int index;
    double sign;  // +1 lower side or equality, −1 upper side
  };

  bool check_input(const QpProblem& p);
  bool factorize(const Eigen::Ref<const Eigen::MatrixXd>& H);
  // d = Jᵀ n for constraint c (n = its signed normal, kept in np_ for rows).
  void compute_d(const QpProblem& p, const Active& c);
  double normal_dot_x(const QpProblem& p, const Active& c) const;
  double rhs(const QpProblem& p, const Active& c) const;
  // Appends c to the active set using the current d (which must be Jᵀ n for c); q → q + 1.
  void add_active(const Active& c, double multiplier);
  // Removes active constraint at position k; q → q − 1.
  void drop_active(int k);
  // Minimiser on the manifold of the active constraints and its multipliers, in closed form.
  void solve_on_manifold(const QpProblem& p);
  // r = R⁻¹ d₁ (first q entries of d).
  void solve_r();
  void set_active_flag(const Active& c, signed char value);
  void warm_seed(const QpProblem& p);
  void dual_iterations(const QpProblem& p);
  void finish(const QpProblem& p);
  void fail(QpStatus status, const ConstraintRef& blocking);
  ConstraintRef to_ref(const Active& c) const;

  QpDimensions dims_;
  QpSettings settings_;
  int n_;

  // Factorisation of H (kept across solves for reuse) and the J, R pair of the current solve.
  Eigen::MatrixXd H_stored_;  // copy of the lower triangle of the last factorised H
  Eigen::MatrixXd L_;         // Cholesky factor (lower)
  Eigen::MatrixXd J0_;        // L⁻ᵀ (upper triangular)
  bool factor_valid_ = false;
  Eigen::MatrixXd J_;
  Eigen::MatrixXd R_;

  // Active set of the current solve (q entries) and its multipliers.
  std::vector<Active> active_;
  int q_ = 0;
  Eigen::VectorXd u_;
  // Per constraint: 0 inactive, +1 active lower/equality, −1 active upper.
  std::vector<signed char> in_flag_;
  std::vector<signed char> bound_flag_;
  std::vector<signed char> eq_dependent_;  // equality skipped as linearly dependent

  // Previous optimal active set (inequalities and bounds only) for the warm start.
  std::vector<Active> previous_;
  int num_previous_ = 0;

  // Scratch vectors.
  Eigen::VectorXd x_;
  Eigen::VectorXd d_;
  Eigen::VectorXd z_;
  Eigen::VectorXd r_;
  Eigen::VectorXd v_;
  Eigen::VectorXd w_;
  Eigen::VectorXd np_;       // normal of the constraint being processed
  Eigen::VectorXd cx_;       // C x
  Eigen::VectorXd in_norm_;  // row norms of C
  Eigen::VectorXd eq_norm_;  // row norms of A_eq

  QpResult result_;
};

}  // namespace mindstep::qp
