#include "reference_qp_solvers.h"

#include <Eigen/LU>
#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace mindstep::qp::test {
namespace {

Eigen::MatrixXd stack_rows(const std::vector<Eigen::VectorXd>& rows, int n) {
  Eigen::MatrixXd m(static_cast<Eigen::Index>(rows.size()), n);
  for (std::size_t k = 0; k < rows.size(); ++k)
    m.row(static_cast<Eigen::Index>(k)) = rows[k].transpose();
  return m;
}

// All finite sides as rows of G x ≥ h. With equalities_out, rows and bounds whose two sides
// coincide become equalities A x = b (appended after A_eq) instead of two opposite inequalities,
// which would leave an interior-point method without a strictly feasible interior.
void one_sided_form(const DenseQp& qp, Eigen::MatrixXd* G, Eigen::VectorXd* h,
                    std::vector<int>* row_of_side, Eigen::MatrixXd* A = nullptr,
                    Eigen::VectorXd* b = nullptr) {
  const int n = qp.n();
  std::vector<Eigen::VectorXd> rows;
  std::vector<double> rhs;
  std::vector<Eigen::VectorXd> eq_rows;
  std::vector<double> eq_rhs;
  for (int i = 0; i < qp.A_eq.rows(); ++i) {
    eq_rows.push_back(qp.A_eq.row(i).transpose());
    eq_rhs.push_back(qp.b_eq[i]);
  }
  auto add = [&](const Eigen::VectorXd& normal, double lower, double upper, int row) {
    if (A != nullptr && lower == upper) {
      eq_rows.push_back(normal);
      eq_rhs.push_back(lower);
      return;
    }
    if (std::isfinite(lower)) {
      rows.push_back(normal);
      rhs.push_back(lower);
      row_of_side->push_back(row);
    }
    if (std::isfinite(upper)) {
      rows.push_back(-normal);
      rhs.push_back(-upper);
      row_of_side->push_back(row);
    }
  };
  for (int i = 0; i < qp.C.rows(); ++i)
    add(qp.C.row(i).transpose(), qp.c_lower[i], qp.c_upper[i], i);
  for (int i = 0; i < qp.x_lower.size(); ++i) {
    add(Eigen::VectorXd::Unit(n, i), qp.x_lower[i], qp.x_upper[i],
        static_cast<int>(qp.C.rows()) + i);
  }
  *G = stack_rows(rows, n);
  *h = Eigen::Map<const Eigen::VectorXd>(rhs.data(), static_cast<Eigen::Index>(rhs.size()));
  if (A != nullptr) {
    *A = stack_rows(eq_rows, n);
    *b = Eigen::Map<const Eigen::VectorXd>(eq_rhs.data(), static_cast<Eigen::Index>(eq_rhs.size()));
  }
}

}  // namespace

std::optional<Eigen::VectorXd> solve_by_enumeration(const DenseQp& qp) {
  const int n = qp.n();
  const int m_eq = static_cast<int>(qp.A_eq.rows());
  Eigen::MatrixXd G;
  Eigen::VectorXd h;
  std::vector<int> row_of_side;
  one_sided_form(qp, &G, &h, &row_of_side);
  const int s = static_cast<int>(G.rows());
  const double tol = 1e-9;
  std::optional<Eigen::VectorXd> best;
  double best_objective = std::numeric_limits<double>::infinity();
  for (unsigned long mask = 0; mask < (1UL << s); ++mask) {
    std::vector<int> set;
    bool admissible = true;
    for (int k = 0; k < s && admissible; ++k) {
      if ((mask >> k) & 1UL) {
        if (!set.empty() && row_of_side[static_cast<std::size_t>(set.back())] ==
                                row_of_side[static_cast<std::size_t>(k)]) {
          admissible = false;
        }
        set.push_back(k);
      }
    }
    const int q = static_cast<int>(set.size());
    if (!admissible || m_eq + q > n) continue;
    // [H  −Aᵀ; A  0] [x; λ] = [−g; b] with A = [A_eq; G_set].
    const int m = m_eq + q;
    Eigen::MatrixXd A(m, n);
    Eigen::VectorXd b(m);
    if (m_eq > 0) {
      A.topRows(m_eq) = qp.A_eq;
      b.head(m_eq) = qp.b_eq;
    }
    for (int k = 0; k < q; ++k) {
      A.row(m_eq + k) = G.row(set[static_cast<std::size_t>(k)]);
      b[m_eq + k] = h[set[static_cast<std::size_t>(k)]];
    }
    Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n + m, n + m);
    K.topLeftCorner(n, n) = qp.H;
    K.topRightCorner(n, m) = -A.transpose();
    K.bottomLeftCorner(m, n) = A;
    Eigen::VectorXd rhs(n + m);
    rhs.head(n) = -qp.g;
    rhs.tail(m) = b;
    Eigen::FullPivLU<Eigen::MatrixXd> lu(K);
    if (lu.rank() < n + m) continue;  // dependent active normals: another set covers this point
    const Eigen::VectorXd sol = lu.solve(rhs);
    const Eigen::VectorXd x = sol.head(n);
    if ((G * x - h).minCoeff() < -tol && s > 0) continue;
    if (m_eq > 0 && (qp.A_eq * x - qp.b_eq).lpNorm<Eigen::Infinity>() > tol) continue;
    if (q > 0 && sol.tail(q).minCoeff() < -tol) continue;
    const double f = qp.objective(x);
    if (f < best_objective) {
      best_objective = f;
      best = x;
    }
  }
  return best;
}

std::optional<InteriorPointSolution> solve_by_interior_point(const DenseQp& qp, double tolerance,
                                                             double acceptable,
                                                             int max_iterations) {
  const int n = qp.n();
  Eigen::MatrixXd G;
  Eigen::VectorXd h;
  Eigen::MatrixXd A;
  Eigen::VectorXd b;
  std::vector<int> row_of_side;
  one_sided_form(qp, &G, &h, &row_of_side, &A, &b);
  const int m_eq = static_cast<int>(A.rows());
  const int m = static_cast<int>(G.rows());

  Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
  Eigen::VectorXd y = Eigen::VectorXd::Zero(m_eq);
  Eigen::VectorXd s = (G * x - h).cwiseMax(1.0);
  Eigen::VectorXd z = Eigen::VectorXd::Ones(m);
  const double scale =
      1.0 + std::max({qp.g.lpNorm<Eigen::Infinity>(), m_eq > 0 ? b.lpNorm<Eigen::Infinity>() : 0.0,
                      m > 0 ? h.lpNorm<Eigen::Infinity>() : 0.0});

  auto max_step = [](const Eigen::VectorXd& v, const Eigen::VectorXd& dv) {
    double alpha = 1.0;
    for (Eigen::Index i = 0; i < v.size(); ++i) {
      if (dv[i] < 0.0) alpha = std::min(alpha, -v[i] / dv[i]);
    }
    return alpha;
  };

  InteriorPointSolution best{x, 0, std::numeric_limits<double>::infinity(), false};
  Eigen::VectorXd best_s = s;
  Eigen::VectorXd best_z = z;
  int since_best = 0;
  for (int it = 0; it < max_iterations; ++it) {
    const Eigen::VectorXd r_d = qp.H * x + qp.g - A.transpose() * y - G.transpose() * z;
    const Eigen::VectorXd r_p = A * x - b;
    const Eigen::VectorXd r_g = G * x - s - h;
    const double mu = m > 0 ? s.dot(z) / m : 0.0;
    const double residual = std::max({r_d.size() ? r_d.lpNorm<Eigen::Infinity>() : 0.0,
                                      r_p.size() ? r_p.lpNorm<Eigen::Infinity>() : 0.0,
                                      r_g.size() ? r_g.lpNorm<Eigen::Infinity>() : 0.0, mu}) /
                            scale;
    if (residual < best.residual) {
      best = InteriorPointSolution{x, it, residual, false};
      best_s = s;
      best_z = z;
      since_best = 0;
    } else if (++since_best > 5) {
      break;  // stalled at round-off level
    }
    if (residual < tolerance) break;

    // Reduced system [H + Gᵀ S⁻¹ Z G, −Aᵀ; A, 0] [dx; dy] = [−r_d + Gᵀ S⁻¹ (r_c − Z r_g); −r_p].
    const Eigen::VectorXd d = z.cwiseQuotient(s);
    Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n + m_eq, n + m_eq);
    K.topLeftCorner(n, n) = qp.H + G.transpose() * d.asDiagonal() * G;
    K.topRightCorner(n, m_eq) = -A.transpose();
    K.bottomLeftCorner(m_eq, n) = A;
    const Eigen::PartialPivLU<Eigen::MatrixXd> lu(K);

    auto newton = [&](const Eigen::VectorXd& r_c, Eigen::VectorXd* dx, Eigen::VectorXd* ds,
                      Eigen::VectorXd* dz) {
      Eigen::VectorXd rhs(n + m_eq);
      rhs.head(n) = -r_d + G.transpose() * (r_c - z.cwiseProduct(r_g)).cwiseQuotient(s);
      rhs.tail(m_eq) = -r_p;
      const Eigen::VectorXd sol = lu.solve(rhs);
      *dx = sol.head(n);
      *ds = G * *dx + r_g;
      *dz = (r_c - z.cwiseProduct(*ds)).cwiseQuotient(s);
      return sol.tail(m_eq).eval();
    };
    Eigen::VectorXd dx, ds, dz;
    // Predictor (affine scaling), then Mehrotra's centring + second-order corrector.
    newton(-s.cwiseProduct(z), &dx, &ds, &dz);
    const double a_aff = std::min(max_step(s, ds), max_step(z, dz));
    const double mu_aff = m > 0 ? (s + a_aff * ds).dot(z + a_aff * dz) / m : 0.0;
    const double sigma = mu > 0.0 ? std::pow(mu_aff / mu, 3) : 0.0;
    const Eigen::VectorXd r_c =
        -s.cwiseProduct(z) - ds.cwiseProduct(dz) + Eigen::VectorXd::Constant(m, sigma * mu);
    const Eigen::VectorXd dy = newton(r_c, &dx, &ds, &dz);
    const double alpha = std::min(1.0, 0.995 * std::min(max_step(s, ds), max_step(z, dz)));
    x += alpha * dx;
    y += alpha * dy;
    s += alpha * ds;
    z += alpha * dz;
  }
  if (!(best.residual < acceptable)) return std::nullopt;

  // Polishing (as in OSQP): the interior-point iterate reveals which sides are active (z > s);
  // the equality-constrained KKT system on that set gives x to round-off, whereas the iterate
  // itself is limited by the conditioning of H + Gᵀ S⁻¹ Z G in the active constraints' null space.
  // The polished point replaces the iterate only if it is primal and dual feasible.
  std::vector<int> active;
  for (int i = 0; i < m; ++i) {
    if (best_z[i] > best_s[i]) active.push_back(i);
  }
  const int q = static_cast<int>(active.size());
  const int k = m_eq + q;
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n + k, n + k);
  Eigen::VectorXd rhs(n + k);
  K.topLeftCorner(n, n) = qp.H;
  rhs.head(n) = -qp.g;
  for (int j = 0; j < k; ++j) {
    const Eigen::VectorXd normal =
        j < m_eq ? Eigen::VectorXd(A.row(j).transpose())
                 : Eigen::VectorXd(G.row(active[static_cast<std::size_t>(j - m_eq)]).transpose());
    K.block(0, n + j, n, 1) = -normal;
    K.block(n + j, 0, 1, n) = normal.transpose();
    rhs[n + j] = j < m_eq ? b[j] : h[active[static_cast<std::size_t>(j - m_eq)]];
  }
  // Minimum-norm solution: degenerate active sets make the multipliers non-unique, not x.
  const Eigen::VectorXd sol = K.completeOrthogonalDecomposition().solve(rhs);
  const Eigen::VectorXd xp = sol.head(n);
  const double tol = 1e-9 * scale;
  const bool primal_ok = (m == 0 || (G * xp - h).minCoeff() > -tol) &&
                         (m_eq == 0 || (A * xp - b).lpNorm<Eigen::Infinity>() < tol);
  const bool dual_ok = q == 0 || sol.tail(q).minCoeff() > -tol;
  const bool stationary = (K * sol - rhs).lpNorm<Eigen::Infinity>() < tol;
  if (primal_ok && dual_ok && stationary) {
    best.x = xp;
    best.polished = true;
  }
  return best;
}

}  // namespace mindstep::qp::test
