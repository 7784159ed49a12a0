// TorqueLimits: the rows hold x's torque (recovered by the equations of motion) between ±τ_max.

#include "controller/constraints/torque_limits.h"

#include <gtest/gtest.h>

#include <random>

#include "controller/constraints/equations_of_motion.h"
#include "qp_term_fixture.h"

namespace mindstep::controller::test {
namespace {

TEST(TorqueLimits, RowsBoundTheTorqueOfXByTheLimits) {
  QpTermFixture f;
  QpLayout layout;
  layout.n = f.model.num_joints();
  layout.nv = f.model.num_velocities();
  layout.nc = 1;
  std::mt19937 rng(3);
  std::normal_distribution<double> n01(0.0, 1.0);
  // Any generalized force per unit w: the rows must use the one they are given.
  Eigen::MatrixXd generalized_forces(layout.nv, layout.nw());
  for (Eigen::Index i = 0; i < generalized_forces.size(); ++i)
    generalized_forces.data()[i] = n01(rng);
  const Eigen::VectorXd tau_max = 0.5 * f.model.effort_limits();
  TorqueLimits limits(tau_max);
  EXPECT_EQ(limits.limits(), tau_max);
  QpStorage qp(layout.nx(), layout.num_equalities(), layout.n + 3);
  limits.assemble(layout, f.dynamics, generalized_forces, qp);

  Eigen::VectorXd x(layout.nx());
  for (Eigen::Index i = 0; i < x.size(); ++i) x[i] = n01(rng);
  Eigen::VectorXd torque(layout.n);
  EquationsOfMotion::joint_torques(layout, f.dynamics, generalized_forces, x, torque);
  const Eigen::VectorXd Cx = qp.C.topRows(layout.n) * x;
  const double scale = 1e-9 * (1.0 + torque.cwiseAbs().maxCoeff());
  EXPECT_LT(((Cx - qp.c_lower.head(layout.n)) - (torque + tau_max)).cwiseAbs().maxCoeff(), scale);
  EXPECT_LT(((qp.c_upper.head(layout.n) - Cx) - (tau_max - torque)).cwiseAbs().maxCoeff(), scale);
  EXPECT_TRUE(qp.C.bottomRows(3).isZero(0.0));  // rows after n untouched
}

}  // namespace
}  // namespace mindstep::controller::test
