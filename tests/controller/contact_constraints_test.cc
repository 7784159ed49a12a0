// ContactConstraints against Simbody's own frame velocities (virtual power: the generalized force
// of the weights times nu is the contact wrench times the surface frame's velocity) and against
// the friction-pyramid geometry.

#include "controller/constraints/contact_constraints.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "controller/surface_frame.h"
#include "controller/whole_body_qp.h"
#include "qp_term_fixture.h"

namespace mindstep::controller::test {
namespace {

struct ContactSetup {
  QpTermFixture f;
  ContactConstraintParameters params;
  std::vector<SurfaceFrame> frames;
  std::vector<Eigen::Vector3d> normals;
  std::vector<double> friction;
  std::vector<ActiveContact> active;
  QpLayout layout;

  ContactSetup() : frames(surface_frames(f.robot, f.model)), active(f.initial_contacts()) {
    params.force_scale = 36.0;
    params.friction_margin = 0.8;
    params.contact_damping = 15.0;
    params.contact_tilt_gain = 70.0;
    normals = scene_normals(f.scene);
    friction = scene_frictions(f.scene);
    layout.n = f.model.num_joints();
    layout.nv = f.model.num_velocities();
    layout.nc = static_cast<int>(active.size());
  }
};

TEST(ContactConstraints, GeneratorsLieOnTheInnerPyramidOfTheMarginedCone) {
  ContactSetup s;
  ASSERT_EQ(s.layout.nc, 2);
  ContactConstraints contacts(s.frames, s.normals, s.friction, s.params, s.layout.nv, 4);
  QpStorage qp(s.layout.nx(), s.layout.num_equalities(), 1);
  std::vector<ContactForces> out(4);
  contacts.assemble(s.layout, s.f.dynamics, s.active, qp, out);
  for (int c = 0; c < s.layout.nc; ++c) {
    const int scene_surface = s.active[static_cast<std::size_t>(c)].scene_surface;
    const double mu = 0.8 * s.friction[static_cast<std::size_t>(scene_surface)];
    EXPECT_DOUBLE_EQ(contacts.friction(c), mu);
    EXPECT_DOUBLE_EQ(out[static_cast<std::size_t>(c)].friction, mu);
    const Eigen::Vector3d n = s.normals[static_cast<std::size_t>(scene_surface)];
    for (int k = 0; k < kContactGenerators; ++k) {
      const Eigen::Vector3d g = contacts.wrench_map().col(kContactGenerators * c + k).head<3>();
      EXPECT_NEAR(g.norm(), 1.0, 1e-12);
      // On the cone's edge: normal component 1/sqrt(1 + μ'²), tangential μ' times it.
      EXPECT_NEAR(g.dot(n), 1.0 / std::sqrt(1.0 + mu * mu), 1e-12);
      EXPECT_NEAR((g - g.dot(n) * n).norm(), mu / std::sqrt(1.0 + mu * mu), 1e-12);
    }
  }
}

TEST(ContactConstraints, GeneralizedForceDoesTheWrenchsVirtualWork) {
  ContactSetup s;
  ContactConstraints contacts(s.frames, s.normals, s.friction, s.params, s.layout.nv, 4);
  QpStorage qp(s.layout.nx(), s.layout.num_equalities(), 1);
  std::vector<ContactForces> out(4);
  contacts.assemble(s.layout, s.f.dynamics, s.active, qp, out);

  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Eigen::VectorXd w(s.layout.nw());
  for (Eigen::Index i = 0; i < w.size(); ++i) w[i] = u(rng);
  contacts.report_forces(s.layout, w, out);

  // Power of the corner forces at the corners' Simbody velocities.
  double corner_power = 0.0;
  for (int c = 0; c < s.layout.nc; ++c) {
    const ContactForces& cf = out[static_cast<std::size_t>(c)];
    const SurfaceFrame& frame = s.frames[static_cast<std::size_t>(cf.robot_surface)];
    const Eigen::Isometry3d link = s.f.model.link_pose(frame.link);
    Eigen::Vector3d total = Eigen::Vector3d::Zero();
    for (int k = 0; k < 4; ++k) {
      const Eigen::Vector3d corner_in_link = frame.corners_in_link[static_cast<std::size_t>(k)];
      EXPECT_LT((link * corner_in_link - cf.corner_position[static_cast<std::size_t>(k)]).norm(),
                1e-12);
      const Eigen::Vector3d v = s.f.model.frame_velocity(frame.link, corner_in_link).head<3>();
      corner_power += cf.corner_force[static_cast<std::size_t>(k)].dot(v);
      total += cf.corner_force[static_cast<std::size_t>(k)];
    }
    EXPECT_LT((total - cf.force).norm(), 1e-9);
    // Independently: s Σ_i w_i g_i over the contact's generators.
    const Eigen::Vector3d expected =
        36.0 *
        contacts.wrench_map().middleCols(kContactGenerators * c, kContactGenerators).topRows<3>() *
        w.segment(kContactGenerators * c, kContactGenerators);
    EXPECT_LT((cf.force - expected).norm(), 1e-9);
    EXPECT_GT(cf.force.dot(cf.normal), 0.0);
  }
  const double generalized_power =
      (contacts.generalized_forces().leftCols(s.layout.nw()) * w).dot(s.f.dynamics.nu);
  EXPECT_NEAR(generalized_power, corner_power, 1e-9 * (1.0 + std::abs(corner_power)));
  EXPECT_GT(std::abs(corner_power), 1.0);  // the check is not 0 = 0
}

TEST(ContactConstraints, NonSlidingRowsAreTheSurfaceJacobianAndItsDampedBias) {
  ContactSetup s;
  // Tilt the robot by 0.1 rad about x so that the soles are not flat on the floor.
  dynamics::FloatingBaseState tilted = s.f.state;
  const double angle = 0.1;
  tilted.base_orientation =
      Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitX()) * tilted.base_orientation;
  s.f.set(tilted);
  ContactConstraints contacts(s.frames, s.normals, s.friction, s.params, s.layout.nv, 4);
  QpStorage qp(s.layout.nx(), s.layout.num_equalities(), 1);
  std::vector<ContactForces> out(4);
  contacts.assemble(s.layout, s.f.dynamics, s.active, qp, out);
  for (int c = 0; c < s.layout.nc; ++c) {
    const SurfaceFrame& frame =
        s.frames[static_cast<std::size_t>(s.active[static_cast<std::size_t>(c)].robot_surface)];
    const Eigen::Matrix<double, 6, 1> v =
        s.f.model.frame_velocity(frame.link, frame.origin_in_link);
    const Eigen::Matrix<double, 6, 1> bias =
        s.f.model.frame_bias_acceleration(frame.link, frame.origin_in_link);
    const int row = 6 + 6 * c;
    const Eigen::Matrix<double, 6, 1> Jnu = qp.A_eq.block(row, 0, 6, s.layout.nv) * s.f.dynamics.nu;
    EXPECT_LT((Jnu - v).norm(), 1e-9 * (1.0 + v.norm()));
    EXPECT_TRUE(qp.A_eq.block(row, s.layout.nv, 6, s.layout.nw()).isZero(0.0));
    const Eigen::Matrix<double, 6, 1> damped = -bias - 15.0 * v;
    EXPECT_LT((qp.b_eq.segment<3>(row) - damped.head<3>()).norm(), 1e-9);
    // The tilt term turns the sole's normal onto the floor's inward normal: about -x, of
    // gain · sin(angle) (the robot was turned about +x; the half-sitting soles are flat to 1 mrad).
    const Eigen::Vector3d tilt = qp.b_eq.segment<3>(row + 3) - damped.tail<3>();
    const Eigen::Vector3d sole_normal =
        s.f.surface_pose(s.active[static_cast<std::size_t>(c)].robot_surface).linear().col(2);
    EXPECT_LT((tilt - 70.0 * sole_normal.cross(-out[static_cast<std::size_t>(c)].normal)).norm(),
              1e-9);
    EXPECT_NEAR(tilt.norm(), 70.0 * std::sin(angle), 70.0 * 1e-3);
    EXPECT_GT(tilt.normalized().dot(-Eigen::Vector3d::UnitX()), 0.999);
  }
}

}  // namespace
}  // namespace mindstep::controller::test
