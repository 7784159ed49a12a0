// DenseQpSolver::solve() must not touch the heap: any allocation from the solver, Eigen or the
// standard library is counted (support/allocation_counter.h).

#include <gtest/gtest.h>
#include <malloc.h>

#include <atomic>
#include <cmath>
#include <cstddef>
#include <limits>
#include <random>
#include <vector>

#include "qp/dense_qp_solver.h"
#include "qp_test_problems.h"
#include "support/allocation_counter.h"

using mindstep::test::AllocationCounter;

namespace mindstep::qp {
namespace {

TEST(DenseQpSolverAllocation, CounterSeesHeapAllocations) {
  long seen = 0;
  {
    AllocationCounter counter;
    Eigen::VectorXd v(1000);
    v.setZero();
    std::vector<int> w(10);
    seen = counter.count();
  }
  EXPECT_GE(seen, 2);
}

TEST(DenseQpSolverAllocation, SolveDoesNotAllocate) {
  std::mt19937 rng(21);
  constexpr int n = 60;
  // Problems of varying sizes (all within the maxima), feasible and erroneous ones, cold and warm.
  std::vector<test::DenseQp> problems;
  for (int k = 0; k < 8; ++k) {
    problems.push_back(
        test::random_feasible_qp(rng, test::RandomQpShape{.n = n,
                                                          .m_eq = 20 + k,
                                                          .m_in = 120 - 5 * k,
                                                          .bounds = k % 2 == 0,
                                                          .target_offset = 0.3 + 0.1 * k,
                                                          .max_slack = 5.0}));
  }
  test::DenseQp infeasible = problems[1];
  const double a = infeasible.C.row(0).dot(infeasible.feasible_point);
  test::add_inequality(&infeasible, infeasible.C.row(0), a + 1.0,
                       std::numeric_limits<double>::infinity());
  test::add_inequality(&infeasible, infeasible.C.row(0), -std::numeric_limits<double>::infinity(),
                       a);
  test::DenseQp indefinite = problems[2];
  indefinite.H(5, 5) = -1.0;
  test::DenseQp nan_data = problems[3];
  nan_data.g[7] = std::numeric_limits<double>::quiet_NaN();
  const Eigen::VectorXd short_g = problems[0].g.head(n - 1);

  DenseQpSolver solver(
      QpDimensions{.num_variables = n, .max_equalities = 40, .max_inequalities = 130});
  for (const test::DenseQp& p : problems) solver.solve(p.view());  // first touch outside the window

  std::vector<QpStatus> statuses;
  statuses.reserve(64);
  long allocations = 0;
  {
    AllocationCounter counter;
    for (int round = 0; round < 3; ++round) {
      for (const test::DenseQp& p : problems) {
        statuses.push_back(solver.solve(p.view()).status());
        statuses.push_back(solver.solve(p.view()).status());  // same H: factor reuse, warm start
      }
      statuses.push_back(solver.solve(infeasible.view()).status());
      statuses.push_back(solver.solve(indefinite.view()).status());
      statuses.push_back(solver.solve(nan_data.view()).status());
      const test::DenseQp& p0 = problems[0];
      statuses.push_back(solver
                             .solve(QpProblem{.H = p0.H,
                                              .g = short_g,
                                              .A_eq = p0.A_eq,
                                              .b_eq = p0.b_eq,
                                              .C = p0.C,
                                              .c_lower = p0.c_lower,
                                              .c_upper = p0.c_upper,
                                              .x_lower = p0.x_lower,
                                              .x_upper = p0.x_upper})
                             .status());
      // Fewer rows than the maximum, passed as blocks of the full matrices.
      const test::DenseQp& p1 = problems[1];
      statuses.push_back(solver
                             .solve(QpProblem{.H = p1.H,
                                              .g = p1.g,
                                              .A_eq = p1.A_eq.topRows(10),
                                              .b_eq = p1.b_eq.head(10),
                                              .C = p1.C.topRows(50),
                                              .c_lower = p1.c_lower.head(50),
                                              .c_upper = p1.c_upper.head(50)})
                             .status());
    }
    allocations = counter.count();
  }
  EXPECT_EQ(allocations, 0);
  int optimal = 0;
  for (QpStatus s : statuses) optimal += s == QpStatus::kOptimal ? 1 : 0;
  EXPECT_EQ(optimal, 3 * (16 + 1));
  EXPECT_EQ(statuses[16], QpStatus::kInfeasible);
  EXPECT_EQ(statuses[17], QpStatus::kNotPositiveDefinite);
  EXPECT_EQ(statuses[18], QpStatus::kInvalidInput);
  EXPECT_EQ(statuses[19], QpStatus::kInvalidInput);
}

}  // namespace
}  // namespace mindstep::qp
