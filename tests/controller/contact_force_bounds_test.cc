// ContactForceBounds: w ≥ 0, and a releasing contact's weights capped so that its normal force
// at the cap is exactly release_load_fraction · m g.

#include "controller/constraints/contact_force_bounds.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "controller/surface_frame.h"
#include "controller/whole_body_qp.h"
#include "qp_term_fixture.h"

namespace mindstep::controller::test {
namespace {

TEST(ContactForceBounds, ReleasingContactCarriesAtMostItsShareOfTheWeight) {
  QpTermFixture f;
  const std::vector<Eigen::Vector3d> normals = scene_normals(f.scene);
  const std::vector<double> friction = scene_frictions(f.scene);
  FsmOutput targets;
  targets.active_contacts = f.initial_contacts();
  ASSERT_EQ(targets.active_contacts.size(), 2u);
  targets.releasing_surface = targets.active_contacts[1].robot_surface;
  targets.release_load_fraction = 0.3;
  QpLayout layout;
  layout.n = f.model.num_joints();
  layout.nv = f.model.num_velocities();
  layout.nc = 2;
  const double mass = f.model.total_mass();
  const double s = mass * 9.81 / 16.0;
  ContactConstraintParameters params;
  params.force_scale = s;
  ContactConstraints contacts(surface_frames(f.robot, f.model), normals, friction, params,
                              layout.nv, 2);
  QpStorage qp(layout.nx(), layout.num_equalities(), 1);
  std::vector<ContactForces> out(2);
  contacts.assemble(layout, f.dynamics, targets.active_contacts, qp, out);
  ContactForceBounds bounds(s, mass, 9.81);
  bounds.assemble_bounds(layout, targets, contacts, qp);

  const auto w_lower = qp.x_lower.segment(layout.nv, layout.nw());
  const auto w_upper = qp.x_upper.segment(layout.nv, layout.nw());
  EXPECT_TRUE(w_lower.isZero(0.0));
  EXPECT_TRUE((w_upper.head(16).array() == std::numeric_limits<double>::infinity()).all());
  // Every weight of the releasing contact at its cap: the normal force is 0.3 m g.
  Eigen::VectorXd w = Eigen::VectorXd::Zero(layout.nw());
  w.tail(16) = w_upper.tail(16);
  contacts.report_forces(layout, w, out);
  EXPECT_NEAR(out[1].force.dot(out[1].normal), 0.3 * mass * 9.81, 1e-9 * mass * 9.81);
  EXPECT_EQ(bounds.release_cap(0.5, -0.2), 0.0);
}

}  // namespace
}  // namespace mindstep::controller::test
