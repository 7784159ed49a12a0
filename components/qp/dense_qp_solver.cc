#include "qp/dense_qp_solver.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>

#include "qp/dense_kernels.h"

namespace mindstep::qp {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::string number(double v) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%g", v);
  return buf;
}

// First non-finite entry of m (column-major order); false when all are finite. Error path only.
bool find_non_finite(const Eigen::Ref<const Eigen::MatrixXd>& m, Eigen::Index* row,
                     Eigen::Index* col) {
  for (Eigen::Index j = 0; j < m.cols(); ++j) {
    for (Eigen::Index i = 0; i < m.rows(); ++i) {
      if (!std::isfinite(m(i, j))) {
        *row = i;
        *col = j;
        return true;
      }
    }
  }
  return false;
}

// First NaN (and, unless allow_infinity, first infinity) of v, or -1.
Eigen::Index find_bad_entry(const Eigen::Ref<const Eigen::VectorXd>& v, bool allow_infinity) {
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (std::isnan(v[i]) || (!allow_infinity && std::isinf(v[i]))) return i;
  }
  return -1;
}

const char* kind_name(ConstraintKind kind) {
  switch (kind) {
    case ConstraintKind::kEquality:
      return "equality row";
    case ConstraintKind::kInequality:
      return "inequality row";
    case ConstraintKind::kBound:
      return "bound on variable";
    case ConstraintKind::kNone:
      break;
  }
  return "no constraint";
}

const char* side_name(ConstraintSide side) {
  switch (side) {
    case ConstraintSide::kEqual:
      return "equal";
    case ConstraintSide::kLower:
      return "lower";
    case ConstraintSide::kUpper:
      return "upper";
  }
  return "?";
}

}  // namespace

void validate(const QpDimensions& dims, const QpSettings& settings) {
  if (dims.num_variables <= 0) {
    throw std::invalid_argument(
        "QpDimensions.num_variables = " + std::to_string(dims.num_variables) + ": expected > 0");
  }
  if (dims.max_equalities < 0) {
    throw std::invalid_argument(
        "QpDimensions.max_equalities = " + std::to_string(dims.max_equalities) + ": expected >= 0");
  }
  if (dims.max_inequalities < 0) {
    throw std::invalid_argument("QpDimensions.max_inequalities = " +
                                std::to_string(dims.max_inequalities) + ": expected >= 0");
  }
  if (settings.max_iterations <= 0) {
    throw std::invalid_argument("QpSettings.max_iterations = " +
                                std::to_string(settings.max_iterations) + ": expected > 0");
  }
  auto check_tolerance = [](const char* field, double value) {
    if (!(value > 0.0 && value < 1.0)) {
      throw std::invalid_argument(std::string("QpSettings.") + field + " = " + number(value) +
                                  ": expected a value in (0, 1)");
    }
  };
  check_tolerance("feasibility_tolerance", settings.feasibility_tolerance);
  check_tolerance("dependence_tolerance", settings.dependence_tolerance);
  check_tolerance("positive_definite_tolerance", settings.positive_definite_tolerance);
}

DenseQpSolver::DenseQpSolver(const QpDimensions& dims, const QpSettings& settings)
    : dims_(dims), settings_(settings), n_(dims.num_variables) {
  validate(dims, settings);
  const int n = n_;
  H_stored_.setZero(n, n);
  L_.setZero(n, n);
  J0_.setZero(n, n);
  J_.setZero(n, n);
  R_.setZero(n, n);
  active_.resize(static_cast<std::size_t>(n));
  u_.setZero(n + 1);
  in_flag_.assign(static_cast<std::size_t>(dims.max_inequalities), 0);
  bound_flag_.assign(static_cast<std::size_t>(n), 0);
  eq_dependent_.assign(static_cast<std::size_t>(dims.max_equalities), 0);
  previous_.resize(static_cast<std::size_t>(n));
  x_.setZero(n);
  d_.setZero(n);
  z_.setZero(n);
  r_.setZero(n);
  v_.setZero(n);
  w_.setZero(n);
  np_.setZero(n);
  cx_.setZero(dims.max_inequalities);
  in_norm_.setZero(dims.max_inequalities);
  eq_norm_.setZero(dims.max_equalities);
  result_.x_.setZero(n);
  result_.lambda_eq_.setZero(dims.max_equalities);
  result_.lambda_in_.setZero(dims.max_inequalities);
  result_.lambda_bound_.setZero(n);
  result_.active_set_.reserve(static_cast<std::size_t>(n));
}

void DenseQpSolver::reset_warm_start() { num_previous_ = 0; }

void DenseQpSolver::invalidate_factorization() { factor_valid_ = false; }

ConstraintRef DenseQpSolver::to_ref(const Active& c) const {
  ConstraintRef ref;
  ref.kind = c.kind;
  ref.index = c.index;
  ref.side = c.kind == ConstraintKind::kEquality
                 ? ConstraintSide::kEqual
                 : (c.sign > 0 ? ConstraintSide::kLower : ConstraintSide::kUpper);
  return ref;
}

void DenseQpSolver::fail(QpStatus status, const ConstraintRef& blocking) {
  result_.status_ = status;
  result_.blocking_ = blocking;
}

bool DenseQpSolver::check_input(const QpProblem& p) {
  QpMessage& msg = result_.message_;
  const auto n = static_cast<Eigen::Index>(n_);
  auto invalid = [this]() {
    fail(QpStatus::kInvalidInput, ConstraintRef{});
    return false;
  };
  if (p.H.rows() != n || p.H.cols() != n) {
    msg.format("H is %ldx%ld, expected %ldx%ld (QpDimensions.num_variables)", long(p.H.rows()),
               long(p.H.cols()), long(n), long(n));
    return invalid();
  }
  if (p.g.size() != n) {
    msg.format("g has %ld entries, expected %ld", long(p.g.size()), long(n));
    return invalid();
  }
  const Eigen::Index m_eq = p.A_eq.rows();
  const Eigen::Index m_in = p.C.rows();
  if (m_eq > 0 && p.A_eq.cols() != n) {
    msg.format("A_eq has %ld columns, expected %ld", long(p.A_eq.cols()), long(n));
    return invalid();
  }
  if (m_eq > dims_.max_equalities) {
    msg.format("A_eq has %ld rows, more than QpDimensions.max_equalities = %d", long(m_eq),
               dims_.max_equalities);
    return invalid();
  }
  if (p.b_eq.size() != m_eq) {
    msg.format("b_eq has %ld entries, A_eq has %ld rows", long(p.b_eq.size()), long(m_eq));
    return invalid();
  }
  if (m_in > 0 && p.C.cols() != n) {
    msg.format("C has %ld columns, expected %ld", long(p.C.cols()), long(n));
    return invalid();
  }
  if (m_in > dims_.max_inequalities) {
    msg.format("C has %ld rows, more than QpDimensions.max_inequalities = %d", long(m_in),
               dims_.max_inequalities);
    return invalid();
  }
  if (p.c_lower.size() != m_in || p.c_upper.size() != m_in) {
    msg.format("c_lower has %ld and c_upper %ld entries, C has %ld rows", long(p.c_lower.size()),
               long(p.c_upper.size()), long(m_in));
    return invalid();
  }
  const Eigen::Index nb = p.x_lower.size();
  if (nb != p.x_upper.size() || (nb != 0 && nb != n)) {
    msg.format("x_lower has %ld and x_upper %ld entries, expected both 0 or both %ld", long(nb),
               long(p.x_upper.size()), long(n));
    return invalid();
  }
  result_.m_eq_ = static_cast<int>(m_eq);
  result_.m_in_ = static_cast<int>(m_in);
  result_.m_bound_ = static_cast<int>(nb);

  Eigen::Index row = 0;
  Eigen::Index col = 0;
  struct Named {
    const char* name;
    const Eigen::Ref<const Eigen::MatrixXd>* m;
  };
  for (const Named& item : {Named{"H", &p.H}, Named{"A_eq", &p.A_eq}, Named{"C", &p.C}}) {
    if (!item.m->allFinite() && find_non_finite(*item.m, &row, &col)) {
      msg.format("%s(%ld, %ld) = %g is not finite", item.name, long(row), long(col),
                 (*item.m)(row, col));
      return invalid();
    }
  }
  struct NamedVector {
    const char* name;
    const Eigen::Ref<const Eigen::VectorXd>* v;
    bool allow_infinity;
  };
  for (const NamedVector& item :
       {NamedVector{"g", &p.g, false}, NamedVector{"b_eq", &p.b_eq, false},
        NamedVector{"c_lower", &p.c_lower, true}, NamedVector{"c_upper", &p.c_upper, true},
        NamedVector{"x_lower", &p.x_lower, true}, NamedVector{"x_upper", &p.x_upper, true}}) {
    const Eigen::Index bad = find_bad_entry(*item.v, item.allow_infinity);
    if (bad >= 0) {
      msg.format("%s[%ld] = %g is %s", item.name, long(bad), (*item.v)[bad],
                 item.allow_infinity ? "NaN" : "not finite");
      return invalid();
    }
  }
  for (Eigen::Index i = 0; i < m_in; ++i) {
    if (p.c_lower[i] == kInf || p.c_upper[i] == -kInf) {
      msg.format(
          "inequality row %ld has bounds [%g, %g]: a lower bound of +inf or an upper bound "
          "of -inf is not a constraint",
          long(i), p.c_lower[i], p.c_upper[i]);
      return invalid();
    }
  }
  for (Eigen::Index i = 0; i < nb; ++i) {
    if (p.x_lower[i] == kInf || p.x_upper[i] == -kInf) {
      msg.format(
          "bounds of variable %ld are [%g, %g]: a lower bound of +inf or an upper bound of "
          "-inf is not a constraint",
          long(i), p.x_lower[i], p.x_upper[i]);
      return invalid();
    }
  }
  return true;
}

bool DenseQpSolver::factorize(const Eigen::Ref<const Eigen::MatrixXd>& H) {
  const int n = n_;
  if (settings_.reuse_factorization && factor_valid_) {
    bool same = true;
    for (int j = 0; j < n && same; ++j) {
      for (int i = j; i < n; ++i) {
        if (H(i, j) != H_stored_(i, j)) {
          same = false;
          break;
        }
      }
    }
    if (same) {
      result_.factorization_reused_ = true;
      return true;
    }
  }
  factor_valid_ = false;
  double max_diag = 0.0;
  for (int j = 0; j < n; ++j) {
    H_stored_.col(j).tail(n - j) = H.col(j).tail(n - j);
    max_diag = std::max(max_diag, H(j, j));
  }
  L_ = H_stored_;
  const double threshold = settings_.positive_definite_tolerance * max_diag;
  // Left-looking Cholesky: column j is updated with all previous columns at once (one gemv).
  for (int j = 0; j < n; ++j) {
    const int below = n - j;
    if (j > 0) {
      w_.head(j) = L_.row(j).head(j).transpose();
      kernels::gemv_n(below, j, &L_(j, 0), n, w_.data(), z_.data());
      L_.col(j).tail(below) -= z_.head(below);
    }
    const double pivot = L_(j, j);
    if (!(pivot > threshold) || !std::isfinite(pivot)) {
      result_.message_.format(
          "Cholesky pivot %d of H is %g (threshold %g = positive_definite_tolerance x max diagonal "
          "%g): H is not positive definite",
          j, pivot, threshold, max_diag);
      fail(QpStatus::kNotPositiveDefinite, ConstraintRef{});
      return false;
    }
    const double ljj = std::sqrt(pivot);
    L_(j, j) = ljj;
    L_.col(j).tail(below - 1) /= ljj;
  }
  // J0 = L⁻ᵀ column by column: solve Lᵀ y = e_j (y is zero below j).
  J0_.setZero();
  for (int j = 0; j < n; ++j) {
    J0_(j, j) = 1.0 / L_(j, j);
    for (int i = j - 1; i >= 0; --i) {
      const int len = j - i;
      J0_(i, j) = -L_.col(i).segment(i + 1, len).dot(J0_.col(j).segment(i + 1, len)) / L_(i, i);
    }
  }
  factor_valid_ = true;
  return true;
}

void DenseQpSolver::compute_d(const QpProblem& p, const Active& c) {
  switch (c.kind) {
    case ConstraintKind::kEquality:
      np_ = p.A_eq.row(c.index).transpose();
      kernels::gemv_t(n_, n_, J_.data(), n_, np_.data(), d_.data());
      break;
    case ConstraintKind::kInequality:
      np_ = c.sign * p.C.row(c.index).transpose();
      kernels::gemv_t(n_, n_, J_.data(), n_, np_.data(), d_.data());
      break;
    case ConstraintKind::kBound:
      d_ = c.sign * J_.row(c.index).transpose();
      break;
    case ConstraintKind::kNone:
      break;
  }
}

double DenseQpSolver::normal_dot_x(const QpProblem& p, const Active& c) const {
  switch (c.kind) {
    case ConstraintKind::kEquality:
      return p.A_eq.row(c.index).dot(x_);
    case ConstraintKind::kInequality:
      return c.sign * p.C.row(c.index).dot(x_);
    case ConstraintKind::kBound:
      return c.sign * x_[c.index];
    case ConstraintKind::kNone:
      break;
  }
  return 0.0;
}

double DenseQpSolver::rhs(const QpProblem& p, const Active& c) const {
  switch (c.kind) {
    case ConstraintKind::kEquality:
      return p.b_eq[c.index];
    case ConstraintKind::kInequality:
      return c.sign > 0 ? p.c_lower[c.index] : -p.c_upper[c.index];
    case ConstraintKind::kBound:
      return c.sign > 0 ? p.x_lower[c.index] : -p.x_upper[c.index];
    case ConstraintKind::kNone:
      break;
  }
  return 0.0;
}

void DenseQpSolver::set_active_flag(const Active& c, signed char value) {
  if (c.kind == ConstraintKind::kInequality) {
    in_flag_[static_cast<std::size_t>(c.index)] = value;
  } else if (c.kind == ConstraintKind::kBound) {
    bound_flag_[static_cast<std::size_t>(c.index)] = value;
  }
}

void DenseQpSolver::add_active(const Active& c, double multiplier) {
  const int q = q_;
  const int m = n_ - q;
  // One Householder reflection P on the trailing columns J₂ ← J₂ P maps d₂ = J₂ᵀ n onto
  // alpha e₁, so that the new Jᵀ N keeps the form [R; 0].
  const double d0 = d_[q];
  double alpha = d0;
  if (m > 1) {
    const double sigma = d_.tail(m - 1).squaredNorm();
    if (sigma > 0.0) {
      const double norm = std::sqrt(d0 * d0 + sigma);
      alpha = d0 > 0.0 ? -norm : norm;  // sign opposite to d0 avoids cancellation in v₀
      v_.head(m) = d_.tail(m);
      v_[0] = d0 - alpha;
      const double beta = 1.0 / (norm * (norm + std::abs(d0)));  // 2 / vᵀv
      double* J2 = J_.col(q).data();
      kernels::gemv_n(n_, m, J2, n_, v_.data(), w_.data());
      w_ *= beta;
      kernels::rank1_update(n_, m, J2, n_, w_.data(), v_.data());
    }
  }
  R_.col(q).head(q) = d_.head(q);
  R_(q, q) = alpha;
  active_[static_cast<std::size_t>(q)] = c;
  u_[q] = multiplier;
  set_active_flag(c, c.sign > 0 ? 1 : -1);
  ++q_;
}

void DenseQpSolver::drop_active(int k) {
  const int q = q_;
  set_active_flag(active_[static_cast<std::size_t>(k)], 0);
  for (int j = k; j < q - 1; ++j) {
    R_.col(j).head(j + 2) = R_.col(j + 1).head(j + 2);
    active_[static_cast<std::size_t>(j)] = active_[static_cast<std::size_t>(j + 1)];
    u_[j] = u_[j + 1];
  }
  // R is now upper Hessenberg from column k on: Givens rotations on rows (j, j+1) restore the
  // triangle; the same rotations applied to columns (j, j+1) of J keep Jᵀ N = [R; 0].
  const int n = n_;
  for (int j = k; j < q - 1; ++j) {
    const double a = R_(j, j);
    const double b = R_(j + 1, j);
    if (b == 0.0) continue;
    const double h = std::hypot(a, b);
    const double c = a / h;
    const double s = b / h;
    R_(j, j) = h;
    R_(j + 1, j) = 0.0;
    for (int jj = j + 1; jj < q - 1; ++jj) {
      const double ra = R_(j, jj);
      const double rb = R_(j + 1, jj);
      R_(j, jj) = c * ra + s * rb;
      R_(j + 1, jj) = -s * ra + c * rb;
    }
    kernels::rotate(n, J_.col(j).data(), J_.col(j + 1).data(), c, s);
  }
  --q_;
}

void DenseQpSolver::solve_r() {
  const int q = q_;
  r_.head(q) = d_.head(q);
  for (int i = q - 1; i >= 0; --i) {
    r_[i] /= R_(i, i);
    r_.head(i) -= r_[i] * R_.col(i).head(i);
  }
}

void DenseQpSolver::solve_on_manifold(const QpProblem& p) {
  // With Jᵀ N = [R; 0] and H⁻¹ = J Jᵀ, the minimiser of the objective subject to Nᵀx = b is
  //   x = J₁ R⁻ᵀ b − J₂ J₂ᵀ g,   with multipliers  u = R⁻¹ (R⁻ᵀ b + J₁ᵀ g).
  const int q = q_;
  const int n = n_;
  kernels::gemv_t(n, n, J_.data(), n, p.g.data(), w_.data());
  for (int i = 0; i < q; ++i) {
    const double b = rhs(p, active_[static_cast<std::size_t>(i)]);
    r_[i] = (b - R_.col(i).head(i).dot(r_.head(i))) / R_(i, i);
  }
  v_.head(q) = r_.head(q);
  v_.tail(n - q) = -w_.tail(n - q);
  kernels::gemv_n(n, n, J_.data(), n, v_.data(), x_.data());
  d_.head(q) = r_.head(q) + w_.head(q);
  solve_r();
  u_.head(q) = r_.head(q);
}

void DenseQpSolver::warm_seed(const QpProblem& p) {
  const int m_in = result_.m_in_;
  const bool has_bounds = result_.m_bound_ > 0;
  const double dep2 = settings_.dependence_tolerance * settings_.dependence_tolerance;
  for (int k = 0; k < num_previous_ && q_ < n_; ++k) {
    const Active& c = previous_[static_cast<std::size_t>(k)];
    if (c.kind == ConstraintKind::kInequality) {
      if (c.index >= m_in || in_flag_[static_cast<std::size_t>(c.index)] != 0 ||
          in_norm_[c.index] == 0.0) {
        continue;
      }
      if (!std::isfinite(c.sign > 0 ? p.c_lower[c.index] : p.c_upper[c.index])) continue;
    } else if (c.kind == ConstraintKind::kBound) {
      if (!has_bounds || bound_flag_[static_cast<std::size_t>(c.index)] != 0) continue;
      if (!std::isfinite(c.sign > 0 ? p.x_lower[c.index] : p.x_upper[c.index])) continue;
    } else {
      continue;
    }
    compute_d(p, c);
    const int m = n_ - q_;
    if (d_.tail(m).squaredNorm() <= dep2 * d_.squaredNorm()) continue;
    add_active(c, 0.0);
  }
  // Prune to dual feasibility: drop the most negative inequality multiplier until none is left.
  for (;;) {
    solve_on_manifold(p);
    int worst = -1;
    double most_negative = 0.0;
    for (int j = 0; j < q_; ++j) {
      if (active_[static_cast<std::size_t>(j)].kind != ConstraintKind::kEquality &&
          u_[j] < most_negative) {
        most_negative = u_[j];
        worst = j;
      }
    }
    if (worst < 0) break;
    drop_active(worst);
  }
  int kept = 0;
  for (int j = 0; j < q_; ++j) {
    kept += active_[static_cast<std::size_t>(j)].kind != ConstraintKind::kEquality ? 1 : 0;
  }
  result_.warm_start_kept_ = kept;
}

void DenseQpSolver::dual_iterations(const QpProblem& p) {
  const int n = n_;
  const int m_in = result_.m_in_;
  const int nb = result_.m_bound_;
  const double tol = settings_.feasibility_tolerance;
  const double dep2 = settings_.dependence_tolerance * settings_.dependence_tolerance;
  for (;;) {
    // Most violated inactive constraint, violation as a distance in x.
    double best = tol;
    Active c{ConstraintKind::kNone, -1, 1.0};
    if (m_in > 0) {
      kernels::gemv_n(m_in, n, p.C.data(), static_cast<int>(p.C.outerStride()), x_.data(),
                      cx_.data());
    }
    for (int i = 0; i < m_in; ++i) {
      if (in_flag_[static_cast<std::size_t>(i)] != 0 || in_norm_[i] == 0.0) continue;
      const double below = p.c_lower[i] - cx_[i];
      const double above = cx_[i] - p.c_upper[i];
      const double viol = std::max(below, above) / in_norm_[i];
      if (viol > best) {
        best = viol;
        c = Active{ConstraintKind::kInequality, i, below > above ? 1.0 : -1.0};
      }
    }
    for (int i = 0; i < nb; ++i) {
      if (bound_flag_[static_cast<std::size_t>(i)] != 0) continue;
      const double below = p.x_lower[i] - x_[i];
      const double above = x_[i] - p.x_upper[i];
      const double viol = std::max(below, above);
      if (viol > best) {
        best = viol;
        c = Active{ConstraintKind::kBound, i, below > above ? 1.0 : -1.0};
      }
    }
    if (c.kind == ConstraintKind::kNone) {
      result_.status_ = QpStatus::kOptimal;
      return;
    }

    double u_plus = 0.0;  // multiplier of c, accumulated over partial steps
    for (;;) {
      if (result_.iterations_ >= settings_.max_iterations) {
        result_.message_.format(
            "no optimum after %d active-set steps (max_iterations); was adding "
            "%s %d (%s)",
            result_.iterations_, kind_name(c.kind), c.index, side_name(to_ref(c).side));
        fail(QpStatus::kMaxIterations, ConstraintRef{});
        return;
      }
      ++result_.iterations_;
      compute_d(p, c);
      const int q = q_;
      const int m = n - q;
      const double d2sq = m > 0 ? d_.tail(m).squaredNorm() : 0.0;
      const bool dependent = m == 0 || d2sq <= dep2 * d_.squaredNorm();
      if (!dependent) kernels::gemv_n(n, m, J_.col(q).data(), n, d_.data() + q, z_.data());
      solve_r();

      // Partial (dual) step: the first active inequality whose multiplier reaches zero.
      double t1 = kInf;
      int k = -1;
      for (int j = 0; j < q; ++j) {
        if (active_[static_cast<std::size_t>(j)].kind == ConstraintKind::kEquality) continue;
        if (r_[j] > 0.0) {
          const double ratio = std::max(u_[j], 0.0) / r_[j];
          if (ratio < t1) {
            t1 = ratio;
            k = j;
          }
        }
      }
      // Full (primal) step: the step that makes c active.
      const double slack = normal_dot_x(p, c) - rhs(p, c);
      const double t2 = dependent ? kInf : std::max(-slack, 0.0) / d2sq;
      if (k < 0 && dependent) {
        const ConstraintRef ref = to_ref(c);
        result_.message_.format(
            "constraints are infeasible: %s %d (%s) cannot be satisfied together "
            "with the %d active constraints",
            kind_name(ref.kind), ref.index, side_name(ref.side), q);
        fail(QpStatus::kInfeasible, ref);
        return;
      }
      if (dependent) {
        u_.head(q) -= t1 * r_.head(q);
        u_plus += t1;
        drop_active(k);
        continue;
      }
      const double t = std::min(t1, t2);
      x_ += t * z_;
      u_.head(q) -= t * r_.head(q);
      u_plus += t;
      if (t2 <= t1) {
        add_active(c, u_plus);
        break;
      }
      drop_active(k);
    }
  }
}

void DenseQpSolver::finish(const QpProblem& p) {
  const int n = n_;
  result_.x_ = x_;
  // ½ xᵀHx from the lower triangle only (the upper one is never read).
  double quad = 0.0;
  for (int j = 0; j < n; ++j) {
    quad += x_[j] * (0.5 * p.H(j, j) * x_[j] + p.H.col(j).tail(n - j - 1).dot(x_.tail(n - j - 1)));
  }
  result_.objective_ = quad + p.g.dot(x_);
  result_.lambda_eq_.head(result_.m_eq_).setZero();
  result_.lambda_in_.head(result_.m_in_).setZero();
  result_.lambda_bound_.head(result_.m_bound_).setZero();
  result_.active_set_.clear();
  for (int j = 0; j < q_; ++j) {
    const Active& c = active_[static_cast<std::size_t>(j)];
    switch (c.kind) {
      case ConstraintKind::kEquality:
        result_.lambda_eq_[c.index] = u_[j];
        break;
      case ConstraintKind::kInequality:
        result_.lambda_in_[c.index] = c.sign * u_[j];
        break;
      case ConstraintKind::kBound:
        result_.lambda_bound_[c.index] = c.sign * u_[j];
        break;
      case ConstraintKind::kNone:
        break;
    }
    result_.active_set_.push_back(to_ref(c));
  }
  if (result_.status_ == QpStatus::kOptimal) {
    num_previous_ = 0;
    for (int j = 0; j < q_; ++j) {
      const Active& c = active_[static_cast<std::size_t>(j)];
      if (c.kind != ConstraintKind::kEquality)
        previous_[static_cast<std::size_t>(num_previous_++)] = c;
    }
  }
}

const QpResult& DenseQpSolver::solve(const QpProblem& p) {
  result_.status_ = QpStatus::kInvalidInput;
  result_.blocking_ = ConstraintRef{};
  result_.message_.clear();
  result_.iterations_ = 0;
  result_.warm_start_kept_ = 0;
  result_.factorization_reused_ = false;
  result_.objective_ = 0.0;
  result_.active_set_.clear();
  result_.m_eq_ = 0;
  result_.m_in_ = 0;
  result_.m_bound_ = 0;
  q_ = 0;
  if (!check_input(p)) return result_;
  const int n = n_;
  const int m_eq = result_.m_eq_;
  const int m_in = result_.m_in_;
  const int nb = result_.m_bound_;
  const double tol = settings_.feasibility_tolerance;

  auto infeasible = [&](const Active& c, const char* why) {
    const ConstraintRef ref = to_ref(c);
    result_.message_.format("%s %d (%s): %s", kind_name(ref.kind), ref.index, side_name(ref.side),
                            why);
    fail(QpStatus::kInfeasible, ref);
  };
  // Contradictory bounds and all-zero rows are decided before any factorisation.
  if (m_in > 0) in_norm_.head(m_in) = p.C.rowwise().norm();
  if (m_eq > 0) eq_norm_.head(m_eq) = p.A_eq.rowwise().norm();
  for (int i = 0; i < m_in; ++i) {
    in_flag_[static_cast<std::size_t>(i)] = 0;
    if (p.c_lower[i] > p.c_upper[i]) {
      infeasible({ConstraintKind::kInequality, i, 1.0}, "lower bound above upper bound");
      return result_;
    }
    if (in_norm_[i] == 0.0 && (p.c_lower[i] > tol || p.c_upper[i] < -tol)) {
      infeasible({ConstraintKind::kInequality, i, p.c_lower[i] > tol ? 1.0 : -1.0},
                 "all-zero row whose bounds exclude 0");
      return result_;
    }
  }
  for (int i = 0; i < n; ++i) bound_flag_[static_cast<std::size_t>(i)] = 0;
  for (int i = 0; i < nb; ++i) {
    if (p.x_lower[i] > p.x_upper[i]) {
      infeasible({ConstraintKind::kBound, i, 1.0}, "lower bound above upper bound");
      return result_;
    }
  }

  if (!factorize(p.H)) return result_;
  J_ = J0_;

  // Equalities first; linearly dependent ones are skipped and checked for consistency below.
  const double dep2 = settings_.dependence_tolerance * settings_.dependence_tolerance;
  for (int i = 0; i < m_eq; ++i) {
    const Active c{ConstraintKind::kEquality, i, 1.0};
    eq_dependent_[static_cast<std::size_t>(i)] = 1;
    if (eq_norm_[i] == 0.0) {
      if (std::abs(p.b_eq[i]) > tol) {
        x_.setZero();
        infeasible(c, "all-zero row with nonzero right-hand side");
        finish(p);
        return result_;
      }
      continue;
    }
    if (q_ == n) continue;
    compute_d(p, c);
    if (d_.tail(n - q_).squaredNorm() <= dep2 * d_.squaredNorm()) continue;
    eq_dependent_[static_cast<std::size_t>(i)] = 0;
    add_active(c, 0.0);
  }
  solve_on_manifold(p);
  for (int i = 0; i < m_eq; ++i) {
    if (eq_dependent_[static_cast<std::size_t>(i)] != 0 && eq_norm_[i] > 0.0 &&
        std::abs(p.A_eq.row(i).dot(x_) - p.b_eq[i]) > tol * eq_norm_[i]) {
      infeasible({ConstraintKind::kEquality, i, 1.0},
                 "linearly dependent on the other equalities and inconsistent with them");
      finish(p);
      return result_;
    }
  }

  if (settings_.warm_start && num_previous_ > 0) warm_seed(p);
  dual_iterations(p);
  finish(p);
  if (result_.status_ == QpStatus::kOptimal) result_.message_.clear();
  return result_;
}

}  // namespace mindstep::qp
