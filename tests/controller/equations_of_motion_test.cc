// EquationsOfMotion against Simbody's inverse dynamics: the base rows' residual and the recovered
// joint torques are the generalized forces M nudot + h that Simbody computes independently, less
// the contact forces.

#include "controller/constraints/equations_of_motion.h"

#include <gtest/gtest.h>

#include <random>

#include "controller/constraints/contact_constraints.h"
#include "controller/surface_frame.h"
#include "controller/whole_body_qp.h"
#include "qp_term_fixture.h"

namespace mindstep::controller::test {
namespace {

TEST(EquationsOfMotion, BaseRowsAndTorquesMatchInverseDynamicsLessTheContactForces) {
  QpTermFixture f;
  const std::vector<Eigen::Vector3d> normals = scene_normals(f.scene);
  const std::vector<double> friction = scene_frictions(f.scene);
  const std::vector<ActiveContact> active = f.initial_contacts();
  QpLayout layout;
  layout.n = f.model.num_joints();
  layout.nv = f.model.num_velocities();
  layout.nc = static_cast<int>(active.size());
  ContactConstraintParameters params;
  params.force_scale = 36.0;
  ContactConstraints contacts(surface_frames(f.robot, f.model), normals, friction, params,
                              layout.nv, 2);
  QpStorage qp(layout.nx(), layout.num_equalities(), 1);
  std::vector<ContactForces> out(2);
  contacts.assemble(layout, f.dynamics, active, qp, out);
  EquationsOfMotion::assemble_base_rows(layout, f.dynamics, contacts.generalized_forces(), qp);

  std::mt19937 rng(5);
  std::normal_distribution<double> n01(0.0, 1.0);
  Eigen::VectorXd x(layout.nx());
  for (Eigen::Index i = 0; i < x.size(); ++i) x[i] = i < layout.nv ? n01(rng) : std::abs(n01(rng));
  Eigen::VectorXd generalized(layout.nv);
  f.model.inverse_dynamics(x.head(layout.nv), generalized);
  const Eigen::VectorXd contact =
      contacts.generalized_forces().leftCols(layout.nw()) * x.tail(layout.nw());
  const Eigen::VectorXd expected = generalized - contact;

  const Eigen::VectorXd base_residual = qp.A_eq.topRows(6) * x - qp.b_eq.head(6);
  EXPECT_LT((base_residual - expected.head(6)).norm(), 1e-7 * expected.head(6).norm());

  Eigen::VectorXd torque(layout.n);
  EquationsOfMotion::joint_torques(layout, f.dynamics, contacts.generalized_forces(), x, torque);
  EXPECT_LT((torque - expected.tail(layout.n)).norm(), 1e-7 * expected.tail(layout.n).norm());
  EXPECT_GT(contact.norm(), 10.0);  // the contact part is not negligible
}

}  // namespace
}  // namespace mindstep::controller::test
