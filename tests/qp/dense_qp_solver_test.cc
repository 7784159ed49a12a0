#include "qp/dense_qp_solver.h"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <cmath>
#include <iostream>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>

#include "qp_test_problems.h"
#include "reference_qp_solvers.h"

namespace mindstep::qp {
namespace {

using test::DenseQp;
using test::RandomQpShape;

constexpr double kInf = std::numeric_limits<double>::infinity();

QpDimensions dims_for(const DenseQp& qp) {
  return QpDimensions{.num_variables = qp.n(),
                      .max_equalities = static_cast<int>(qp.A_eq.rows()),
                      .max_inequalities = static_cast<int>(qp.C.rows())};
}

void expect_kkt(const DenseQp& qp, const QpResult& r, double tol) {
  const test::KktResiduals k = test::kkt_residuals(
      qp, r.x(), r.lambda_eq(), r.lambda_in(),
      qp.x_lower.size() ? Eigen::VectorXd(r.lambda_bound()) : Eigen::VectorXd());
  const double scale = 1.0 + qp.g.lpNorm<Eigen::Infinity>();
  EXPECT_LE(k.stationarity, tol * scale);
  EXPECT_LE(k.primal, tol);
  EXPECT_LE(k.dual, tol);
  EXPECT_LE(k.complementarity, tol * scale);
  EXPECT_NEAR(r.objective(), qp.objective(r.x()), 1e-9 * (1.0 + std::abs(r.objective())));
}

// Multipliers are nonzero only on listed active constraints, whose sides hold with equality.
void expect_active_set_consistent(const DenseQp& qp, const QpResult& r) {
  Eigen::VectorXd listed_in = Eigen::VectorXd::Zero(qp.C.rows());
  Eigen::VectorXd listed_bound = Eigen::VectorXd::Zero(qp.n());
  for (const ConstraintRef& c : r.active_set()) {
    if (c.kind == ConstraintKind::kInequality) {
      listed_in[c.index] = 1.0;
      const double target =
          c.side == ConstraintSide::kLower ? qp.c_lower[c.index] : qp.c_upper[c.index];
      EXPECT_NEAR(qp.C.row(c.index).dot(r.x()), target, 1e-8);
    } else if (c.kind == ConstraintKind::kBound) {
      listed_bound[c.index] = 1.0;
      const double target =
          c.side == ConstraintSide::kLower ? qp.x_lower[c.index] : qp.x_upper[c.index];
      EXPECT_NEAR(r.x()[c.index], target, 1e-8);
    }
  }
  for (int i = 0; i < qp.C.rows(); ++i) {
    if (listed_in[i] == 0.0) {
      EXPECT_EQ(r.lambda_in()[i], 0.0) << "row " << i;
    }
  }
  for (int i = 0; i < r.lambda_bound().size(); ++i) {
    if (listed_bound[i] == 0.0) {
      EXPECT_EQ(r.lambda_bound()[i], 0.0) << "variable " << i;
    }
  }
}

TEST(DenseQpSolver, UnconstrainedMinimumIsMinusHInverseG) {
  std::mt19937 rng(1);
  const DenseQp base = test::random_feasible_qp(rng, RandomQpShape{.n = 12, .m_in = 0});
  const DenseQp qp = test::unconstrained_qp(base.H, base.g);
  DenseQpSolver solver(dims_for(qp));
  const QpResult& r = solver.solve(qp.view());
  ASSERT_EQ(r.status(), QpStatus::kOptimal) << r.message();
  const Eigen::VectorXd expected = -qp.H.ldlt().solve(qp.g);
  EXPECT_LE((r.x() - expected).lpNorm<Eigen::Infinity>(), 1e-10);
  EXPECT_EQ(r.iterations(), 0);
  EXPECT_TRUE(r.active_set().empty());
}

TEST(DenseQpSolver, EqualityConstrainedMatchesKktSystem) {
  std::mt19937 rng(2);
  const DenseQp qp = test::random_feasible_qp(rng, RandomQpShape{.n = 30, .m_eq = 12, .m_in = 0});
  DenseQpSolver solver(dims_for(qp));
  const QpResult& r = solver.solve(qp.view());
  ASSERT_EQ(r.status(), QpStatus::kOptimal) << r.message();
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(42, 42);
  K.topLeftCorner(30, 30) = qp.H;
  K.topRightCorner(30, 12) = -qp.A_eq.transpose();
  K.bottomLeftCorner(12, 30) = qp.A_eq;
  Eigen::VectorXd rhs(42);
  rhs << -qp.g, qp.b_eq;
  const Eigen::VectorXd sol = K.fullPivLu().solve(rhs);
  EXPECT_LE((r.x() - sol.head(30)).lpNorm<Eigen::Infinity>(), 1e-9);
  EXPECT_LE((r.lambda_eq() - sol.tail(12)).lpNorm<Eigen::Infinity>(), 1e-8);
  expect_kkt(qp, r, 1e-9);
}

// The reference solvers share nothing; their agreement validates the cross-checks below.
TEST(DenseQpSolver, ReferenceSolversAgreeOnSmallProblems) {
  std::mt19937 rng(3);
  int compared = 0;
  for (int trial = 0; trial < 60; ++trial) {
    RandomQpShape shape{.n = 2 + trial % 4,
                        .m_eq = trial % 3 == 0 ? 1 : 0,
                        .m_in = 2 + trial % 5,
                        .bounds = trial % 2 == 0};
    if (shape.bounds) shape.m_in = std::min(shape.m_in, 3);
    const DenseQp qp = test::random_feasible_qp(rng, shape);
    const auto enumerated = test::solve_by_enumeration(qp);
    const auto ipm = test::solve_by_interior_point(qp);
    ASSERT_TRUE(enumerated.has_value()) << "trial " << trial;
    ASSERT_TRUE(ipm.has_value()) << "trial " << trial;
    EXPECT_LE((*enumerated - ipm->x).lpNorm<Eigen::Infinity>(), 1e-7) << "trial " << trial;
    ++compared;
  }
  EXPECT_EQ(compared, 60);
}

TEST(DenseQpSolver, SmallRandomProblemsMatchActiveSetEnumeration) {
  std::mt19937 rng(4);
  int with_active = 0;
  for (int trial = 0; trial < 300; ++trial) {
    RandomQpShape shape{.n = 2 + trial % 5,
                        .m_eq = trial % 4 == 0 ? 1 + trial % 2 : 0,
                        .m_in = 1 + trial % 7,
                        .bounds = trial % 3 == 0};
    if (shape.bounds) shape.m_in = std::min(shape.m_in, 3);
    shape.m_eq = std::min(shape.m_eq, shape.n - 1);
    const DenseQp qp = test::random_feasible_qp(rng, shape);
    DenseQpSolver solver(dims_for(qp));
    const QpResult& r = solver.solve(qp.view());
    ASSERT_EQ(r.status(), QpStatus::kOptimal) << "trial " << trial << ": " << r.message();
    const auto reference = test::solve_by_enumeration(qp);
    ASSERT_TRUE(reference.has_value());
    EXPECT_LE((r.x() - *reference).lpNorm<Eigen::Infinity>(), 1e-6) << "trial " << trial;
    expect_kkt(qp, r, 1e-9);
    expect_active_set_consistent(qp, r);
    with_active += r.active_set().size() > static_cast<std::size_t>(shape.m_eq) ? 1 : 0;
  }
  // The generator must exercise the inequality machinery, not just unconstrained minima.
  EXPECT_GT(with_active, 150);
}

TEST(DenseQpSolver, WholeBodySizedProblemsSatisfyKktAndMatchInteriorPoint) {
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> n_dist(36, 80);
  for (int trial = 0; trial < 12; ++trial) {
    RandomQpShape shape;
    shape.n = n_dist(rng);
    shape.m_eq = std::uniform_int_distribution<int>(6, std::min(40, shape.n - 10))(rng);
    shape.m_in = std::uniform_int_distribution<int>(50, 200)(rng);
    shape.bounds = trial % 2 == 0;
    shape.target_offset = trial % 3 == 0 ? 1.0 : 0.3;  // near-vertex and interior-face optima
    shape.max_slack = trial % 3 == 0 ? 2.0 : 5.0;
    const DenseQp qp = test::random_feasible_qp(rng, shape);
    DenseQpSolver solver(dims_for(qp));
    const QpResult& r = solver.solve(qp.view());
    ASSERT_EQ(r.status(), QpStatus::kOptimal) << "trial " << trial << ": " << r.message();
    expect_kkt(qp, r, 1e-8);
    expect_active_set_consistent(qp, r);
    const auto reference = test::solve_by_interior_point(qp);
    ASSERT_TRUE(reference.has_value()) << "trial " << trial;
    EXPECT_LE((r.x() - reference->x).lpNorm<Eigen::Infinity>(), 1e-6) << "trial " << trial;
    EXPECT_GT(r.active_set().size(), static_cast<std::size_t>(shape.m_eq)) << "trial " << trial;
    std::cout << "n=" << shape.n << " m_eq=" << shape.m_eq << " m_in=" << shape.m_in
              << " bounds=" << shape.bounds << ": " << r.iterations() << " iterations, "
              << r.active_set().size()
              << " active, |x-x_ipm|=" << (r.x() - reference->x).lpNorm<Eigen::Infinity>() << "\n";
  }
}

TEST(DenseQpSolver, DuplicateRowsGiveTheSameSolution) {
  std::mt19937 rng(6);
  const DenseQp qp = test::random_feasible_qp(rng, RandomQpShape{.n = 20, .m_eq = 4, .m_in = 40});
  DenseQpSolver plain_solver(dims_for(qp));
  const QpResult& plain = plain_solver.solve(qp.view());
  ASSERT_EQ(plain.status(), QpStatus::kOptimal);
  ASSERT_FALSE(plain.active_set().size() <= 4u);
  // Duplicate every row of C (once scaled, once exact) and every equality.
  DenseQp dup = qp;
  for (int i = 0; i < qp.C.rows(); ++i) {
    test::add_inequality(&dup, qp.C.row(i), qp.c_lower[i], qp.c_upper[i]);
    test::add_inequality(&dup, 3.0 * qp.C.row(i), 3.0 * qp.c_lower[i], 3.0 * qp.c_upper[i]);
  }
  for (int i = 0; i < qp.A_eq.rows(); ++i) test::add_equality(&dup, qp.A_eq.row(i), qp.b_eq[i]);
  DenseQpSolver dup_solver(dims_for(dup));
  const QpResult& r = dup_solver.solve(dup.view());
  ASSERT_EQ(r.status(), QpStatus::kOptimal) << r.message();
  EXPECT_LE((r.x() - plain.x()).lpNorm<Eigen::Infinity>(), 1e-9);
  expect_kkt(dup, r, 1e-9);
}

TEST(DenseQpSolver, RedundantEqualitiesAreSkippedWhenConsistent) {
  std::mt19937 rng(7);
  DenseQp qp = test::random_feasible_qp(rng, RandomQpShape{.n = 15, .m_eq = 5, .m_in = 20});
  DenseQpSolver ref_solver(dims_for(qp));
  const Eigen::VectorXd expected = ref_solver.solve(qp.view()).x();
  ASSERT_EQ(ref_solver.result().status(), QpStatus::kOptimal);
  // A combination of the existing rows with the matching right-hand side, and a zero row.
  test::add_equality(&qp, qp.A_eq.row(0) + 2.0 * qp.A_eq.row(3), qp.b_eq[0] + 2.0 * qp.b_eq[3]);
  test::add_equality(&qp, Eigen::RowVectorXd::Zero(15), 0.0);
  DenseQpSolver solver(dims_for(qp));
  const QpResult& r = solver.solve(qp.view());
  ASSERT_EQ(r.status(), QpStatus::kOptimal) << r.message();
  EXPECT_LE((r.x() - expected).lpNorm<Eigen::Infinity>(), 1e-9);
  expect_kkt(qp, r, 1e-9);
  int listed_equalities = 0;
  for (const ConstraintRef& c : r.active_set())
    listed_equalities += c.kind == ConstraintKind::kEquality;
  EXPECT_EQ(listed_equalities, 5);
}

TEST(DenseQpSolver, InconsistentDependentEqualitiesAreInfeasible) {
  std::mt19937 rng(8);
  DenseQp qp = test::random_feasible_qp(rng, RandomQpShape{.n = 10, .m_eq = 3, .m_in = 5});
  test::add_equality(&qp, qp.A_eq.row(1) - qp.A_eq.row(2), qp.b_eq[1] - qp.b_eq[2] + 0.5);
  DenseQpSolver solver(dims_for(qp));
  const QpResult& r = solver.solve(qp.view());
  EXPECT_EQ(r.status(), QpStatus::kInfeasible);
  EXPECT_EQ(r.blocking_constraint(),
            (ConstraintRef{ConstraintKind::kEquality, 3, ConstraintSide::kEqual}));
  EXPECT_NE(r.message().find("equality row 3"), std::string_view::npos) << r.message();
}

TEST(DenseQpSolver, WeaklyActiveAndDegenerateVertexConstraints) {
  // min ½‖x − (1, 1)‖²: the unconstrained optimum (1, 1) lies on x₀ + x₁ ≤ 2 (zero multiplier),
  // and three more constraints pass through it (x₀ ≤ 1, x₁ ≤ 1, x₀ − x₁ ≥ 0).
  DenseQp qp = test::unconstrained_qp(Eigen::MatrixXd::Identity(2, 2), Eigen::Vector2d(-1, -1));
  test::add_inequality(&qp, Eigen::RowVector2d(1, 1), -kInf, 2.0);
  test::add_inequality(&qp, Eigen::RowVector2d(1, 0), -kInf, 1.0);
  test::add_inequality(&qp, Eigen::RowVector2d(0, 1), -kInf, 1.0);
  test::add_inequality(&qp, Eigen::RowVector2d(1, -1), 0.0, kInf);
  DenseQpSolver solver(dims_for(qp));
  const QpResult& weak = solver.solve(qp.view());
  ASSERT_EQ(weak.status(), QpStatus::kOptimal) << weak.message();
  EXPECT_LE((weak.x() - Eigen::Vector2d(1, 1)).lpNorm<Eigen::Infinity>(), 1e-12);
  expect_kkt(qp, weak, 1e-12);

  // Shift the target to (2, 1.5): now the vertex (1, 1) of the four constraints is the optimum
  // and the problem is degenerate (four constraints active in 2-D, multipliers not unique).
  qp.g = Eigen::Vector2d(-2, -1.5);
  const QpResult& vertex = solver.solve(qp.view());
  ASSERT_EQ(vertex.status(), QpStatus::kOptimal) << vertex.message();
  EXPECT_LE((vertex.x() - Eigen::Vector2d(1, 1)).lpNorm<Eigen::Infinity>(), 1e-12);
  expect_kkt(qp, vertex, 1e-12);
  const auto reference = test::solve_by_enumeration(qp);
  ASSERT_TRUE(reference.has_value());
  EXPECT_LE((vertex.x() - *reference).lpNorm<Eigen::Infinity>(), 1e-9);
}

TEST(DenseQpSolver, RandomProblemsWithManyWeaklyActiveRows) {
  // Rows through the unconstrained minimum and rows through the optimum of a first solve are
  // weakly active; the solver must still satisfy the KKT conditions.
  std::mt19937 rng(9);
  for (int trial = 0; trial < 20; ++trial) {
    DenseQp qp = test::random_feasible_qp(
        rng, RandomQpShape{.n = 12, .m_eq = 2, .m_in = 15, .zero_slack_probability = 0.5});
    DenseQpSolver solver(dims_for(qp));
    const Eigen::VectorXd first = solver.solve(qp.view()).x();
    ASSERT_EQ(solver.result().status(), QpStatus::kOptimal);
    std::normal_distribution<double> normal(0.0, 1.0);
    for (int k = 0; k < 6; ++k) {
      Eigen::RowVectorXd row(12);
      for (int j = 0; j < 12; ++j) row[j] = normal(rng);
      const double value = row.dot(first);
      test::add_inequality(&qp, row, k % 2 ? value : -kInf, k % 2 ? kInf : value);
    }
    DenseQpSolver weak_solver(dims_for(qp));
    const QpResult& r = weak_solver.solve(qp.view());
    ASSERT_EQ(r.status(), QpStatus::kOptimal) << r.message();
    EXPECT_LE((r.x() - first).lpNorm<Eigen::Infinity>(), 1e-8) << "trial " << trial;
    expect_kkt(qp, r, 1e-8);
  }
}

TEST(DenseQpSolver, ContradictoryBoundsAreInfeasible) {
  DenseQp qp = test::unconstrained_qp(Eigen::MatrixXd::Identity(3, 3), Eigen::Vector3d(1, 2, 3));
  test::add_inequality(&qp, Eigen::RowVector3d(1, 0, 0), -1.0, 1.0);
  test::add_inequality(&qp, Eigen::RowVector3d(0, 1, 1), 2.0, 1.0);
  DenseQpSolver solver(dims_for(qp));
  const QpResult& r = solver.solve(qp.view());
  EXPECT_EQ(r.status(), QpStatus::kInfeasible);
  EXPECT_EQ(r.blocking_constraint().kind, ConstraintKind::kInequality);
  EXPECT_EQ(r.blocking_constraint().index, 1);

  DenseQp bounded =
      test::unconstrained_qp(Eigen::MatrixXd::Identity(3, 3), Eigen::Vector3d(1, 2, 3));
  bounded.x_lower = Eigen::Vector3d(0, 0, 5);
  bounded.x_upper = Eigen::Vector3d(1, 1, 4);
  DenseQpSolver bounded_solver(dims_for(bounded));
  const QpResult& rb = bounded_solver.solve(bounded.view());
  EXPECT_EQ(rb.status(), QpStatus::kInfeasible);
  EXPECT_EQ(rb.blocking_constraint().kind, ConstraintKind::kBound);
  EXPECT_EQ(rb.blocking_constraint().index, 2);
}

TEST(DenseQpSolver, ConflictingRowsAreDetectedByTheDualMethod) {
  // x₀ + x₁ ≥ 2 and x₀ + x₁ ≤ 1 in separate rows, x₂ = 0, and a bound: no feasible point.
  DenseQp qp = test::unconstrained_qp(Eigen::MatrixXd::Identity(3, 3), Eigen::Vector3d(1, -1, 0));
  test::add_inequality(&qp, Eigen::RowVector3d(1, 1, 0), 2.0, kInf);
  test::add_inequality(&qp, Eigen::RowVector3d(2, 2, 0), -kInf, 2.0);
  test::add_equality(&qp, Eigen::RowVector3d(0, 0, 1), 0.0);
  DenseQpSolver solver(dims_for(qp));
  const QpResult& r = solver.solve(qp.view());
  EXPECT_EQ(r.status(), QpStatus::kInfeasible);
  EXPECT_EQ(r.blocking_constraint().kind, ConstraintKind::kInequality);
  EXPECT_LT(r.iterations(), 10);
}

TEST(DenseQpSolver, RandomInfeasibleProblemsTerminateAsInfeasible) {
  std::mt19937 rng(10);
  for (int trial = 0; trial < 20; ++trial) {
    DenseQp qp = test::random_feasible_qp(rng, RandomQpShape{.n = 40, .m_eq = 10, .m_in = 80});
    // A pair of rows c x ≥ a + 1 and c x ≤ a that no point satisfies, with c a random direction.
    std::normal_distribution<double> normal(0.0, 1.0);
    Eigen::RowVectorXd row(40);
    for (int j = 0; j < 40; ++j) row[j] = normal(rng);
    test::add_inequality(&qp, row, 1.0, kInf);
    test::add_inequality(&qp, -row, 0.0, kInf);
    DenseQpSolver solver(dims_for(qp));
    const QpResult& r = solver.solve(qp.view());
    EXPECT_EQ(r.status(), QpStatus::kInfeasible) << "trial " << trial << ": " << r.message();
    EXPECT_NE(r.blocking_constraint().kind, ConstraintKind::kNone);
    EXPECT_LT(r.iterations(), solver.settings().max_iterations);
  }
}

TEST(DenseQpSolver, IterationLimitGivesMaxIterations) {
  std::mt19937 rng(11);
  const DenseQp qp = test::random_feasible_qp(rng, RandomQpShape{.n = 40, .m_eq = 5, .m_in = 100});
  DenseQpSolver full(dims_for(qp));
  ASSERT_EQ(full.solve(qp.view()).status(), QpStatus::kOptimal);
  const int needed = full.result().iterations();
  ASSERT_GT(needed, 3);
  DenseQpSolver limited(dims_for(qp), QpSettings{.max_iterations = needed - 1});
  const QpResult& r = limited.solve(qp.view());
  EXPECT_EQ(r.status(), QpStatus::kMaxIterations);
  EXPECT_EQ(r.iterations(), needed - 1);
  EXPECT_FALSE(r.message().empty());
  DenseQpSolver exact(dims_for(qp), QpSettings{.max_iterations = needed});
  EXPECT_EQ(exact.solve(qp.view()).status(), QpStatus::kOptimal);
}

TEST(DenseQpSolver, IndefiniteHessianIsReported) {
  Eigen::Matrix3d H;
  H << 2, 0, 0, 0, 1, 3, 0, 3, 1;  // eigenvalues 2, 4, −2
  const DenseQp qp = test::unconstrained_qp(H, Eigen::Vector3d(1, 1, 1));
  DenseQpSolver solver(dims_for(qp));
  const QpResult& r = solver.solve(qp.view());
  EXPECT_EQ(r.status(), QpStatus::kNotPositiveDefinite);
  EXPECT_NE(r.message().find("pivot 2"), std::string_view::npos) << r.message();
  // A positive definite H afterwards works (the failed factor is not reused).
  const DenseQp good =
      test::unconstrained_qp(Eigen::Matrix3d::Identity(), Eigen::Vector3d(1, 1, 1));
  EXPECT_EQ(solver.solve(good.view()).status(), QpStatus::kOptimal);
  EXPECT_FALSE(solver.result().factorization_reused());
}

TEST(DenseQpSolver, InvalidInputNamesBothSizes) {
  std::mt19937 rng(12);
  const DenseQp qp = test::random_feasible_qp(rng, RandomQpShape{.n = 6, .m_eq = 2, .m_in = 4});
  DenseQpSolver solver(dims_for(qp));

  const Eigen::VectorXd short_g = qp.g.head(5);
  const QpResult& r1 = solver.solve(QpProblem{.H = qp.H,
                                              .g = short_g,
                                              .A_eq = qp.A_eq,
                                              .b_eq = qp.b_eq,
                                              .C = qp.C,
                                              .c_lower = qp.c_lower,
                                              .c_upper = qp.c_upper});
  EXPECT_EQ(r1.status(), QpStatus::kInvalidInput);
  EXPECT_NE(r1.message().find("g has 5 entries, expected 6"), std::string_view::npos)
      << r1.message();

  const Eigen::VectorXd short_b = qp.b_eq.head(1);
  EXPECT_EQ(solver
                .solve(QpProblem{.H = qp.H,
                                 .g = qp.g,
                                 .A_eq = qp.A_eq,
                                 .b_eq = short_b,
                                 .C = qp.C,
                                 .c_lower = qp.c_lower,
                                 .c_upper = qp.c_upper})
                .status(),
            QpStatus::kInvalidInput);
  EXPECT_NE(solver.result().message().find("b_eq has 1 entries, A_eq has 2 rows"),
            std::string_view::npos)
      << solver.result().message();

  DenseQp too_many = qp;
  test::add_inequality(&too_many, Eigen::RowVectorXd::Ones(6), 0.0, 1.0);
  EXPECT_EQ(solver.solve(too_many.view()).status(), QpStatus::kInvalidInput);
  EXPECT_NE(
      solver.result().message().find("C has 5 rows, more than QpDimensions.max_inequalities = 4"),
      std::string_view::npos)
      << solver.result().message();

  DenseQp nan_qp = qp;
  nan_qp.C(2, 3) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(solver.solve(nan_qp.view()).status(), QpStatus::kInvalidInput);
  EXPECT_NE(solver.result().message().find("C(2, 3)"), std::string_view::npos)
      << solver.result().message();

  DenseQp nan_bound = qp;
  nan_bound.c_upper[1] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(solver.solve(nan_bound.view()).status(), QpStatus::kInvalidInput);
  EXPECT_NE(solver.result().message().find("c_upper[1]"), std::string_view::npos);

  // The solver recovers on valid data.
  EXPECT_EQ(solver.solve(qp.view()).status(), QpStatus::kOptimal);
}

TEST(DenseQpSolver, ConstructionRejectsBadSettings) {
  EXPECT_THROW(DenseQpSolver(QpDimensions{.num_variables = 0}), std::invalid_argument);
  try {
    DenseQpSolver solver(QpDimensions{.num_variables = 3},
                         QpSettings{.feasibility_tolerance = -1.0});
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("QpSettings.feasibility_tolerance = -1"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(DenseQpSolver(QpDimensions{.num_variables = 3}, QpSettings{.max_iterations = 0}),
               std::invalid_argument);
  EXPECT_THROW(DenseQpSolver(QpDimensions{.num_variables = 3, .max_equalities = -1}),
               std::invalid_argument);
}

TEST(DenseQpSolver, FewerRowsThanTheMaximumAndChangingCounts) {
  std::mt19937 rng(13);
  DenseQpSolver solver(
      QpDimensions{.num_variables = 30, .max_equalities = 10, .max_inequalities = 60});
  for (int trial = 0; trial < 10; ++trial) {
    const DenseQp qp = test::random_feasible_qp(
        rng, RandomQpShape{
                 .n = 30, .m_eq = trial % 11, .m_in = 60 - 5 * trial, .bounds = trial % 2 == 1});
    const QpResult& r = solver.solve(qp.view());
    ASSERT_EQ(r.status(), QpStatus::kOptimal) << r.message();
    EXPECT_EQ(r.lambda_eq().size(), qp.A_eq.rows());
    EXPECT_EQ(r.lambda_in().size(), qp.C.rows());
    expect_kkt(qp, r, 1e-8);
    const auto reference = test::solve_by_interior_point(qp);
    ASSERT_TRUE(reference.has_value());
    EXPECT_LE((r.x() - reference->x).lpNorm<Eigen::Infinity>(), 1e-6);
  }
}

// A sequence of slowly varying whole-body-sized problems (a controller's consecutive ticks): the
// matrices drift, and a drifting feasible point keeps every tick feasible.
std::vector<DenseQp> slowly_varying_sequence(std::mt19937& rng, int ticks, bool vary_hessian) {
  const RandomQpShape shape{
      .n = 60, .m_eq = 36, .m_in = 100, .bounds = true, .target_offset = 0.3, .max_slack = 5.0};
  const DenseQp base = test::random_feasible_qp(rng, shape);
  const Eigen::VectorXd& x0 = base.feasible_point;
  std::vector<DenseQp> sequence;
  for (int k = 0; k < ticks; ++k) {
    DenseQp tick = base;
    const double phase = 0.05 * k;
    Eigen::VectorXd xk = x0;
    for (int i = 0; i < xk.size(); ++i) {
      xk[i] += 0.05 * std::sin(phase + i);
      tick.g[i] += 1.0 * std::sin(phase + 0.5 * i);
    }
    tick.A_eq *= 1.0 + 0.01 * std::sin(phase);
    tick.A_eq.col(k % 60).array() += 0.01 * std::cos(phase);
    tick.b_eq = tick.A_eq * xk;
    tick.C.array() += 0.002 * std::sin(phase);
    const Eigen::VectorXd shift = tick.C * xk - base.C * x0;
    tick.c_lower += shift;
    tick.c_upper += shift;
    tick.x_lower += xk - x0;
    tick.x_upper += xk - x0;
    tick.feasible_point = xk;
    if (vary_hessian) tick.H.diagonal().array() += 0.05 * (1.0 + std::sin(phase));
    sequence.push_back(tick);
  }
  return sequence;
}

TEST(DenseQpSolver, WarmStartMatchesColdStartWithFewerIterations) {
  for (const bool vary_hessian : {false, true}) {
    std::mt19937 rng(14);
    const std::vector<DenseQp> sequence = slowly_varying_sequence(rng, 40, vary_hessian);
    const QpDimensions dims = dims_for(sequence.front());
    DenseQpSolver warm(dims);
    DenseQpSolver cold(dims, QpSettings{.warm_start = false, .reuse_factorization = false});
    long warm_iterations = 0;
    long cold_iterations = 0;
    int reused = 0;
    int kept = 0;
    for (std::size_t k = 0; k < sequence.size(); ++k) {
      const QpResult& rw = warm.solve(sequence[k].view());
      const QpResult& rc = cold.solve(sequence[k].view());
      ASSERT_EQ(rw.status(), QpStatus::kOptimal) << "tick " << k << ": " << rw.message();
      ASSERT_EQ(rc.status(), QpStatus::kOptimal) << "tick " << k << ": " << rc.message();
      EXPECT_LE((rw.x() - rc.x()).lpNorm<Eigen::Infinity>(), 1e-9) << "tick " << k;
      expect_kkt(sequence[k], rw, 1e-8);
      if (k > 0) {
        warm_iterations += rw.iterations();
        cold_iterations += rc.iterations();
        kept += rw.warm_start_kept();
      }
      reused += rw.factorization_reused() ? 1 : 0;
      EXPECT_FALSE(rc.factorization_reused());
    }
    std::cout << (vary_hessian ? "H varying" : "H constant") << ": over " << sequence.size() - 1
              << " warm ticks, warm " << warm_iterations << " iterations (" << kept
              << " constraints kept from the previous tick), cold " << cold_iterations
              << " iterations; factor reused " << reused << " times\n";
    EXPECT_LT(warm_iterations * 3, cold_iterations);
    EXPECT_EQ(reused, vary_hessian ? 0 : static_cast<int>(sequence.size()) - 1);
    ::testing::Test::RecordProperty(vary_hessian ? "warm_iterations_h_varying" : "warm_iterations",
                                    std::to_string(warm_iterations));
    ::testing::Test::RecordProperty(vary_hessian ? "cold_iterations_h_varying" : "cold_iterations",
                                    std::to_string(cold_iterations));
  }
}

TEST(DenseQpSolver, WarmStartSurvivesChangedConstraintSets) {
  // The previous active set refers to rows that vanish, turn one-sided or become redundant.
  std::mt19937 rng(15);
  DenseQpSolver warm(
      QpDimensions{.num_variables = 25, .max_equalities = 5, .max_inequalities = 80});
  DenseQpSolver cold(QpDimensions{.num_variables = 25, .max_equalities = 5, .max_inequalities = 80},
                     QpSettings{.warm_start = false});
  for (int trial = 0; trial < 30; ++trial) {
    DenseQp qp = test::random_feasible_qp(rng, RandomQpShape{.n = 25,
                                                             .m_eq = trial % 6,
                                                             .m_in = 80 - 2 * (trial % 20),
                                                             .bounds = trial % 3 != 0,
                                                             .target_offset = 0.5});
    if (trial % 4 == 1) qp.c_upper.setConstant(kInf);
    const QpResult& rw = warm.solve(qp.view());
    const QpResult& rc = cold.solve(qp.view());
    ASSERT_EQ(rw.status(), QpStatus::kOptimal) << rw.message();
    ASSERT_EQ(rc.status(), QpStatus::kOptimal) << rc.message();
    EXPECT_LE((rw.x() - rc.x()).lpNorm<Eigen::Infinity>(), 1e-9) << "trial " << trial;
    expect_kkt(qp, rw, 1e-8);
  }
}

TEST(DenseQpSolver, FactorizationIsReusedOnlyForAnIdenticalHessian) {
  std::mt19937 rng(16);
  DenseQp qp = test::random_feasible_qp(rng, RandomQpShape{.n = 20, .m_eq = 3, .m_in = 30});
  DenseQpSolver solver(dims_for(qp));
  ASSERT_EQ(solver.solve(qp.view()).status(), QpStatus::kOptimal);
  EXPECT_FALSE(solver.result().factorization_reused());
  ASSERT_EQ(solver.solve(qp.view()).status(), QpStatus::kOptimal);
  EXPECT_TRUE(solver.result().factorization_reused());
  EXPECT_EQ(solver.result().iterations(), 0);  // same problem, warm: nothing left to do

  qp.H(5, 3) += 1e-3;
  qp.H(3, 5) += 1e-3;
  const QpResult& changed = solver.solve(qp.view());
  ASSERT_EQ(changed.status(), QpStatus::kOptimal);
  EXPECT_FALSE(changed.factorization_reused());
  DenseQpSolver fresh(dims_for(qp));
  EXPECT_LE((changed.x() - fresh.solve(qp.view()).x()).lpNorm<Eigen::Infinity>(), 1e-10);

  solver.invalidate_factorization();
  EXPECT_FALSE(solver.solve(qp.view()).factorization_reused());
  solver.reset_warm_start();
  EXPECT_EQ(solver.solve(qp.view()).warm_start_kept(), 0);
}

}  // namespace
}  // namespace mindstep::qp
