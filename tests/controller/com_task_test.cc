// ComTask: its rows times w are the total contact force over m (from the corner forces the
// contacts report), the velocity it reads from the momentum is Simbody's CoM velocity, and its
// residual vanishes for forces that give the commanded CoM acceleration.

#include "controller/tasks/com_task.h"

#include <gtest/gtest.h>

#include <random>

#include "controller/constraints/contact_constraints.h"
#include "controller/surface_frame.h"
#include "controller/whole_body_qp.h"
#include "qp_term_fixture.h"

namespace mindstep::controller::test {
namespace {

TEST(ComTask, RowsAreTheTotalContactForceAndTheTargetIsThePdAccelerationLessGravity) {
  QpTermFixture f;
  const std::vector<Eigen::Vector3d> normals = scene_normals(f.scene);
  const std::vector<double> friction = scene_frictions(f.scene);
  const std::vector<ActiveContact> active = f.initial_contacts();
  QpLayout layout;
  layout.n = f.model.num_joints();
  layout.nv = f.model.num_velocities();
  layout.nc = static_cast<int>(active.size());
  const double mass = f.model.total_mass();
  const double s = mass * 9.81 / 16.0;
  ContactConstraintParameters params;
  params.force_scale = s;
  ContactConstraints contacts(surface_frames(f.robot, f.model), normals, friction, params,
                              layout.nv, 3);
  QpStorage qp(layout.nx(), layout.num_equalities(), 1);
  std::vector<ContactForces> out(3);
  contacts.assemble(layout, f.dynamics, active, qp, out);
  qp.reset(layout);

  const Eigen::Vector3d gravity(0.0, 0.0, -9.81);
  ComTask task(1000.0, 40.0, 12.0, mass, gravity, 3);
  const Eigen::Vector3d com = f.model.center_of_mass();
  const Eigen::Vector3d target = com + Eigen::Vector3d(0.02, -0.01, 0.005);
  const Eigen::Vector3d target_velocity(0.05, 0.0, -0.02);
  const double error =
      task.add(layout, f.dynamics, contacts.wrench_map(), s, target, target_velocity, qp);
  EXPECT_NEAR(error, Eigen::Vector3d(0.02, -0.01, 0.005).norm(), 1e-12);
  const Eigen::Vector3d com_velocity = f.model.center_of_mass_velocity();
  ASSERT_GT(com_velocity.norm(), 0.05);  // the seeded velocity makes the damping term matter
  const Eigen::Vector3d expected_b =
      40.0 * (target - com) + 12.0 * (target_velocity - com_velocity) - gravity;
  EXPECT_LT((task.target() - expected_b).norm(), 1e-9);

  std::mt19937 rng(23);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Eigen::VectorXd w(layout.nw());
  for (Eigen::Index i = 0; i < w.size(); ++i) w[i] = u(rng);
  contacts.report_forces(layout, w, out);
  const Eigen::Vector3d total = out[0].force + out[1].force;
  const Eigen::Vector3d rows_w = task.rows().leftCols(layout.nw()) * w;
  EXPECT_LT((rows_w - total / mass).norm(), 1e-12 * total.norm());

  // H and g: w AᵀA and −w Aᵀb on the weights only.
  const Eigen::MatrixXd A = task.rows().leftCols(layout.nw());
  EXPECT_LT((qp.H.bottomRightCorner(layout.nw(), layout.nw()) - 1000.0 * A.transpose() * A).norm(),
            1e-9);
  EXPECT_LT((qp.g.tail(layout.nw()) + 1000.0 * A.transpose() * expected_b).norm(), 1e-6);
  EXPECT_TRUE(qp.H.topRows(layout.nv).isZero(0.0));
  EXPECT_TRUE(qp.g.head(layout.nv).isZero(0.0));

  // Weights whose total force gives m c̈* − m g: the task's residual is zero (least squares on
  // the 3 rows; 32 weights leave room).
  const Eigen::VectorXd w_exact = A.completeOrthogonalDecomposition().solve(expected_b);
  EXPECT_LT((A * w_exact - expected_b).norm(), 1e-9);
  const double objective =
      0.5 * w_exact.dot(qp.H.bottomRightCorner(layout.nw(), layout.nw()) * w_exact) +
      qp.g.tail(layout.nw()).dot(w_exact);
  EXPECT_NEAR(objective, -0.5 * 1000.0 * expected_b.squaredNorm(), 1e-6 * expected_b.squaredNorm());
}

TEST(ComTask, WithoutContactsNothingIsAdded) {
  QpTermFixture f;
  QpLayout layout;
  layout.n = f.model.num_joints();
  layout.nv = f.model.num_velocities();
  QpStorage qp(layout.nx(), 6, 1);
  qp.reset(layout);
  ComTask task(1000.0, 40.0, 12.0, f.model.total_mass(), Eigen::Vector3d(0, 0, -9.81), 2);
  const Eigen::MatrixXd no_contacts = Eigen::MatrixXd::Zero(6, 32);
  const Eigen::Vector3d com = f.model.center_of_mass();
  EXPECT_NEAR(task.add(layout, f.dynamics, no_contacts, 1.0, com + Eigen::Vector3d(0.1, 0, 0),
                       Eigen::Vector3d::Zero(), qp),
              0.1, 1e-12);
  EXPECT_TRUE(qp.H.isZero(0.0));
  EXPECT_TRUE(qp.g.isZero(0.0));
}

}  // namespace
}  // namespace mindstep::controller::test
