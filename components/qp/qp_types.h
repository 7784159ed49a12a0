#pragma once
// Data types of the dense strictly convex QP
//
//   minimise    ½ xᵀ H x + gᵀ x
//   subject to  A_eq x = b_eq,   c_lower ≤ C x ≤ c_upper,   x_lower ≤ x ≤ x_upper,
//
// shared by the solver (dense_qp_solver.h) and its callers (the whole-body controller).

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string_view>

namespace mindstep::qp {

/// A 0×0 matrix / 0-vector standing for an absent constraint block.
const Eigen::MatrixXd& no_matrix();
const Eigen::VectorXd& no_vector();

/// Non-owning view of one QP instance; the referenced data must outlive the solve() call.
/// Pass blocks of preallocated buffers (e.g. `C_buffer.topRows(m)`) to vary the number of rows
/// between ticks without allocating; an expression that is not a plain column-major block is
/// evaluated into a temporary by Eigen::Ref (which allocates). The members cannot be reassigned
/// (Eigen::Ref); build a new QpProblem for every solve, which costs nothing (it holds pointers).
///
/// Sizes: n variables; H n×n (only the lower triangle is read, H must be positive definite);
/// g n; A_eq m_eq×n and b_eq m_eq; C m_in×n with c_lower, c_upper m_in (use ∓infinity for a
/// one-sided row, equal values are allowed); x_lower, x_upper either both empty (no simple bounds)
/// or both of size n (∓infinity for an unbounded variable). A block with zero rows may be 0×0.
struct QpProblem {
  Eigen::Ref<const Eigen::MatrixXd> H;
  Eigen::Ref<const Eigen::VectorXd> g;
  Eigen::Ref<const Eigen::MatrixXd> A_eq{no_matrix()};
  Eigen::Ref<const Eigen::VectorXd> b_eq{no_vector()};
  Eigen::Ref<const Eigen::MatrixXd> C{no_matrix()};
  Eigen::Ref<const Eigen::VectorXd> c_lower{no_vector()};
  Eigen::Ref<const Eigen::VectorXd> c_upper{no_vector()};
  Eigen::Ref<const Eigen::VectorXd> x_lower{no_vector()};
  Eigen::Ref<const Eigen::VectorXd> x_upper{no_vector()};
};

/// Outcome of a solve.
enum class QpStatus : std::uint8_t {
  kOptimal,        ///< x satisfies the KKT conditions to the solver's tolerances.
  kInfeasible,     ///< No x satisfies the constraints; QpResult::blocking_constraint says
                   ///< which constraint could not be added.
  kMaxIterations,  ///< QpSettings::max_iterations active-set steps without reaching optimality.
  kNotPositiveDefinite,  ///< The Cholesky factorisation of H failed (H not positive definite).
  kInvalidInput,         ///< Dimension mismatch or NaN in the data; QpResult::message() says which.
};

/// "optimal", "infeasible", ...
std::string_view to_string(QpStatus status);

/// Which family a constraint belongs to.
enum class ConstraintKind : std::uint8_t {
  kEquality,    ///< row of A_eq
  kInequality,  ///< row of C
  kBound,       ///< simple bound on one variable
  kNone,        ///< no constraint (e.g. the blocking constraint of an optimal solve)
};

/// Which side of a constraint holds with equality.
enum class ConstraintSide : std::uint8_t {
  kEqual,  ///< equality constraint
  kLower,  ///< C_i x = c_lower_i (resp. x_i = x_lower_i)
  kUpper,  ///< C_i x = c_upper_i (resp. x_i = x_upper_i)
};

/// One constraint: index is the row of A_eq or C, or the variable of a bound.
struct ConstraintRef {
  ConstraintKind kind = ConstraintKind::kNone;
  int index = -1;
  ConstraintSide side = ConstraintSide::kEqual;

  friend bool operator==(const ConstraintRef&, const ConstraintRef&) = default;
};

/// Fixed-capacity, allocation-free text (the solver fills it inside the control loop).
class QpMessage {
 public:
  static constexpr std::size_t kCapacity = 256;
  /// printf-style formatting, truncated to kCapacity - 1 characters.
  void format(const char* fmt, ...) __attribute__((format(printf, 2, 3)));
  void clear() { text_[0] = '\0'; }
  std::string_view view() const { return std::string_view(text_.data()); }

 private:
  std::array<char, kCapacity> text_{};
};

}  // namespace mindstep::qp
