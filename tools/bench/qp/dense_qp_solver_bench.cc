// Whole-body-sized QP of one control tick, solved cold and warm over a sequence of slowly varying
// ticks. Structure as in the controller: variables are the 36 joint accelerations (6 floating
// base + 30 joints) and 24 contact forces (8 sole corners × 3); 36 equalities (floating-base
// dynamics, contact-point accelerations, 6 locked joints); 100 inequalities (32 friction-pyramid
// faces, 8 minimum normal forces, 30 two-sided torque limits, 30 two-sided acceleration limits).
// Matrices are seeded random stand-ins with that sparsity and scaling, not a robot model.

#include <benchmark/benchmark.h>

#include <Eigen/Core>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "qp/dense_qp_solver.h"

namespace mindstep::qp {
namespace {

constexpr int kDofs = 36;
constexpr int kJoints = 30;
constexpr int kPoints = 8;
constexpr int kForces = 3 * kPoints;
constexpr int kN = kDofs + kForces;
constexpr int kEq = 6 + kForces + 6;
constexpr int kIn = 4 * kPoints + kPoints + 2 * kJoints;
constexpr double kInf = std::numeric_limits<double>::infinity();

struct Tick {
  Eigen::MatrixXd H, A_eq, C;
  Eigen::VectorXd g, b_eq, c_lower, c_upper;
  QpProblem view() const {
    return QpProblem{
        .H = H, .g = g, .A_eq = A_eq, .b_eq = b_eq, .C = C, .c_lower = c_lower, .c_upper = c_upper};
  }
};

Eigen::MatrixXd gaussian(std::mt19937& rng, int rows, int cols, double scale) {
  std::normal_distribution<double> normal(0.0, scale);
  Eigen::MatrixXd m(rows, cols);
  for (int j = 0; j < cols; ++j) {
    for (int i = 0; i < rows; ++i) m(i, j) = normal(rng);
  }
  return m;
}

// `ticks` consecutive control problems; with vary_hessian the task Jacobians (hence H) drift too.
std::vector<Tick> whole_body_sequence(int ticks, bool vary_hessian) {
  std::mt19937 rng(2014);
  const Eigen::MatrixXd B = gaussian(rng, kDofs, kDofs, 1.0);
  const Eigen::MatrixXd M =
      B * B.transpose() / kDofs + 0.05 * Eigen::MatrixXd::Identity(kDofs, kDofs);
  const Eigen::MatrixXd Jc = gaussian(rng, kForces, kDofs, 0.5);
  const Eigen::MatrixXd J_com = gaussian(rng, 3, kDofs, 0.3);
  const Eigen::MatrixXd J_foot = gaussian(rng, 6, kDofs, 0.5);
  const Eigen::MatrixXd J_drift = gaussian(rng, 6, kDofs, 0.05);
  // A consistent operating point: accelerations and forces inside the friction cones.
  const Eigen::VectorXd qdd0 = gaussian(rng, kDofs, 1, 0.5);
  Eigen::VectorXd f0(kForces);
  for (int p = 0; p < kPoints; ++p) f0.segment<3>(3 * p) << 5.0, -3.0, 60.0 + 5.0 * p;
  const double mu = 0.7;

  std::vector<Tick> sequence;
  for (int k = 0; k < ticks; ++k) {
    const double phase = 0.01 * k;
    Tick t;
    // Objective: CoM and swing-foot tasks, joint posture, force regularisation.
    const Eigen::MatrixXd Jf =
        vary_hessian ? Eigen::MatrixXd(J_foot + std::sin(phase) * J_drift) : J_foot;
    t.H = Eigen::MatrixXd::Zero(kN, kN);
    t.H.topLeftCorner(kDofs, kDofs) = 100.0 * J_com.transpose() * J_com +
                                      50.0 * Jf.transpose() * Jf +
                                      1.0 * Eigen::MatrixXd::Identity(kDofs, kDofs);
    t.H.bottomRightCorner(kForces, kForces) = 1e-3 * Eigen::MatrixXd::Identity(kForces, kForces);
    Eigen::Vector3d a_com(0.3 * std::sin(phase), 0.2 * std::cos(phase), -0.1);
    Eigen::VectorXd a_foot(6);
    a_foot << 2.0 + std::sin(3 * phase), 0.5, 3.0 * std::cos(2 * phase), 0.0, 0.1, 0.0;
    t.g = Eigen::VectorXd::Zero(kN);
    t.g.head(kDofs) = -100.0 * J_com.transpose() * a_com - 50.0 * Jf.transpose() * a_foot;
    t.g.tail(kForces) = -1e-3 * f0;  // prefer the nominal force distribution

    // Equalities: base dynamics M_b q̈ − J_bᵀ f = −h_b, contact accelerations J_c q̈ = −J̇_c q̇,
    // and 6 locked joints q̈_j = 0. Right-hand sides from the operating point, slowly drifting.
    t.A_eq = Eigen::MatrixXd::Zero(kEq, kN);
    t.A_eq.block(0, 0, 6, kDofs) = M.topRows(6);
    t.A_eq.block(0, kDofs, 6, kForces) = -Jc.leftCols(6).transpose();
    t.A_eq.block(6, 0, kForces, kDofs) = Jc;
    for (int j = 0; j < 6; ++j) t.A_eq(6 + kForces + j, 6 + 4 * j) = 1.0;
    Eigen::VectorXd x0(kN);
    x0 << qdd0, f0;
    for (int j = 0; j < 6; ++j) x0[6 + 4 * j] = 0.0;
    x0.head(kDofs) += 0.2 * std::sin(phase) * Eigen::VectorXd::Ones(kDofs);
    for (int j = 0; j < 6; ++j) x0[6 + 4 * j] = 0.0;
    t.b_eq = t.A_eq * x0;

    // Inequalities.
    t.C = Eigen::MatrixXd::Zero(kIn, kN);
    t.c_lower = Eigen::VectorXd::Constant(kIn, -kInf);
    t.c_upper = Eigen::VectorXd::Constant(kIn, kInf);
    int row = 0;
    for (int p = 0; p < kPoints; ++p) {
      const int fx = kDofs + 3 * p;
      // |f_x| ≤ μ f_z, |f_y| ≤ μ f_z as four faces μ f_z ± f_{x,y} ≥ 0.
      for (int axis = 0; axis < 2; ++axis) {
        for (const double s : {1.0, -1.0}) {
          t.C(row, fx + 2) = mu;
          t.C(row, fx + axis) = s;
          t.c_lower[row++] = 0.0;
        }
      }
      t.C(row, fx + 2) = 1.0;
      t.c_lower[row++] = 10.0;  // keep contact: minimum normal force, N
    }
    // Torque limits: τ = M_j q̈ + h_j − J_jᵀ f within ±τ_max around the operating point's.
    const Eigen::MatrixXd torque_map =
        (Eigen::MatrixXd(kJoints, kN) << M.bottomRows(kJoints), -Jc.rightCols(kJoints).transpose())
            .finished();
    const Eigen::VectorXd tau0 = torque_map * x0;
    for (int j = 0; j < kJoints; ++j) {
      t.C.row(row) = torque_map.row(j);
      t.c_lower[row] = tau0[j] - 4.0;
      t.c_upper[row++] = tau0[j] + 4.0;
    }
    // Joint acceleration limits (velocity dampers give the same form).
    for (int j = 0; j < kJoints; ++j) {
      t.C(row, 6 + j) = 1.0;
      t.c_lower[row] = x0[6 + j] - 1.5;
      t.c_upper[row++] = x0[6 + j] + 1.5;
    }
    sequence.push_back(std::move(t));
  }
  return sequence;
}

void run(benchmark::State& state, bool warm, bool vary_hessian) {
  const std::vector<Tick> sequence = whole_body_sequence(400, vary_hessian);
  DenseQpSolver solver(
      QpDimensions{.num_variables = kN, .max_equalities = kEq, .max_inequalities = kIn},
      QpSettings{.warm_start = warm, .reuse_factorization = warm});
  std::size_t k = 0;
  long iterations = 0;
  long active = 0;
  long solves = 0;
  long failures = 0;
  solver.solve(sequence[0].view());
  for (auto _ : state) {
    k = (k + 1) % sequence.size();
    if (k == 0) k = 1;  // keep consecutive ticks consecutive (the wrap would be a jump)
    const QpResult& r = solver.solve(sequence[k].view());
    benchmark::DoNotOptimize(r.x().data());
    iterations += r.iterations();
    active += static_cast<long>(r.active_set().size());
    failures += r.optimal() ? 0 : 1;
    ++solves;
  }
  state.counters["iterations"] = benchmark::Counter(static_cast<double>(iterations) / solves);
  state.counters["active"] = benchmark::Counter(static_cast<double>(active) / solves);
  state.counters["failures"] = benchmark::Counter(static_cast<double>(failures));
}

void BM_WholeBodyQpCold(benchmark::State& state) { run(state, false, false); }
void BM_WholeBodyQpWarm(benchmark::State& state) { run(state, true, false); }
void BM_WholeBodyQpWarmChangingHessian(benchmark::State& state) { run(state, true, true); }
void BM_WholeBodyQpColdChangingHessian(benchmark::State& state) { run(state, false, true); }

BENCHMARK(BM_WholeBodyQpCold)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_WholeBodyQpWarm)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_WholeBodyQpColdChangingHessian)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_WholeBodyQpWarmChangingHessian)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace mindstep::qp

BENCHMARK_MAIN();
