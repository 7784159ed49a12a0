// The QP's layout, dynamics and storage: sizes, the dynamics against Simbody's inverse dynamics
// and kinetic energy, and reset() clearing only the layout's part.

#include "controller/whole_body_qp_problem.h"

#include <gtest/gtest.h>

#include <random>

#include "qp_term_fixture.h"

namespace mindstep::controller::test {
namespace {

TEST(QpLayout, SizesFollowTheContacts) {
  QpLayout layout;
  layout.n = 30;
  layout.nv = 36;
  layout.nc = 3;
  EXPECT_EQ(layout.nw(), 48);
  EXPECT_EQ(layout.nx(), 84);
  EXPECT_EQ(layout.num_equalities(), 24);
}

TEST(RobotDynamics, MatchesSimbodysInverseDynamicsAndEnergy) {
  QpTermFixture f;
  const RobotDynamics& d = f.dynamics;
  EXPECT_EQ(d.model, &f.model);
  EXPECT_EQ(d.state, &f.state);
  EXPECT_EQ(d.nu.head<3>(), f.state.base_linear_velocity);
  EXPECT_EQ(d.nu.tail(f.model.num_joints()), f.state.joint_velocities);
  EXPECT_NEAR(0.5 * d.nu.dot(d.M * d.nu), f.model.kinetic_energy(),
              1e-9 * f.model.kinetic_energy());
  std::mt19937 rng(29);
  std::normal_distribution<double> n01(0.0, 1.0);
  Eigen::VectorXd nudot(f.model.num_velocities());
  for (Eigen::Index i = 0; i < nudot.size(); ++i) nudot[i] = n01(rng);
  Eigen::VectorXd tau(f.model.num_velocities());
  f.model.inverse_dynamics(nudot, tau);
  EXPECT_LT((d.M * nudot + d.h - tau).norm(), 1e-8 * tau.norm());
}

TEST(QpStorage, ResetClearsTheLayoutsObjectiveAndEqualitiesOnly) {
  QpLayout layout;
  layout.n = 2;
  layout.nv = 8;
  layout.nc = 1;
  QpStorage qp(40, 20, 5);
  qp.H.setConstant(1.0);
  qp.g.setConstant(1.0);
  qp.A_eq.setConstant(1.0);
  qp.C.setConstant(1.0);
  qp.reset(layout);
  EXPECT_TRUE(qp.H.topLeftCorner(24, 24).isZero(0.0));
  EXPECT_DOUBLE_EQ(qp.H.sum(), 40.0 * 40.0 - 24.0 * 24.0);
  EXPECT_DOUBLE_EQ(qp.g.sum(), 16.0);
  EXPECT_DOUBLE_EQ(qp.A_eq.sum(), 20.0 * 40.0 - 12.0 * 24.0);
  EXPECT_DOUBLE_EQ(qp.C.sum(), 5.0 * 40.0);
}

}  // namespace
}  // namespace mindstep::controller::test
