// Compliant contact: the normal law against a computation from the contact points, Coulomb
// friction on a slope (stick below the friction angle, slide with g(sin - mu cos) above), and a
// link's collision box hitting a stair edge.

#include "plant/contact_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "plant/plant_simulation.h"
#include "plant_fixtures.h"

namespace mindstep::plant {
namespace {

TEST(ContactModelTest, SurfaceWrenchEqualsHuntCrossleySumOverItsPoints) {
  const robot::RobotModel model = test::hrp2_model();
  PlantSimulation sim(model, test::hrp2_scene(model, "flat_ground"));
  const ContactConfig& c = sim.contact().config();
  const double k_point = c.stiffness / (c.grid_x * c.grid_y);
  for (std::size_t s = 0; s < sim.state().contacts.size(); ++s) {
    const SurfaceContactState& contact = sim.state().contacts[s];
    const robot::ContactSurface& surface = model.surface(contact.name);
    const Eigen::Isometry3d X =
        sim.robot().link_pose(sim.robot().link_index(surface.frame)) * surface.pose;
    // Grid points recomputed here from the surface rectangle (at rest: no damping, and fresh
    // anchors carry no tangential force).
    Eigen::Vector3d force = Eigen::Vector3d::Zero(), torque = Eigen::Vector3d::Zero();
    for (int i = 0; i < c.grid_x; ++i) {
      for (int j = 0; j < c.grid_y; ++j) {
        const Eigen::Vector3d local(surface.half_x * (2.0 * i / (c.grid_x - 1) - 1.0),
                                    surface.half_y * (2.0 * j / (c.grid_y - 1) - 1.0), 0.0);
        const Eigen::Vector3d p = X * local;
        const double depth = -p.z();
        if (depth <= 0.0) continue;
        const Eigen::Vector3d f(0, 0, k_point * std::pow(depth, 1.5));
        force += f;
        torque += (p - X.translation()).cross(f);
      }
    }
    EXPECT_LT((contact.force - force).norm(), 1e-9 * (1.0 + force.norm())) << contact.name;
    EXPECT_LT((contact.torque - torque).norm(), 1e-9 * (1.0 + torque.norm())) << contact.name;
    EXPECT_EQ(contact.in_contact, force.norm() > 0.0) << contact.name;
  }
  // The settled placement carries the weight: 2 soles x (F/k)^(2/3) sink.
  const double weight = sim.robot().total_mass() * 9.81;
  EXPECT_NEAR(sim.state().contacts[0].force.z() + sim.state().contacts[1].force.z(), weight,
              0.02 * weight);
}

// A 10-kg box resting on its sole on a slope.
struct SlopeRun {
  double displacement;  // along the slope, m (positive downhill)
  double acceleration;  // fitted, m/s²
};

SlopeRun slide(double slope, double mu, double seconds) {
  const std::filesystem::path urdf = std::filesystem::path(::testing::TempDir()) / "brick.urdf";
  std::ofstream(urdf) << "<robot name='brick'><link name='brick'><inertial><mass value='10'/>"
                         "<inertia ixx='0.05' ixy='0' ixz='0' iyy='0.05' iyz='0' izz='0.05'/>"
                         "</inertial></link></robot>";
  robot::ContactSurface sole;
  sole.name = "Bottom";
  sole.frame = "brick";
  sole.pose = Eigen::Isometry3d::Identity();
  sole.pose.translation() = Eigen::Vector3d(0, 0, -0.05);
  sole.pose.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
  sole.half_x = 0.1;
  sole.half_y = 0.1;
  const robot::RobotModel model = robot::load_robot_urdf(urdf, {sole});

  const Eigen::Matrix3d R(Eigen::AngleAxisd(slope, Eigen::Vector3d::UnitY()));
  robot::Scene scene;
  scene.name = "slope";
  robot::SceneBody ramp;
  ramp.name = "ramp";
  ramp.half_extents = Eigen::Vector3d(5, 5, 0.5);
  ramp.pose = Eigen::Isometry3d::Identity();
  ramp.pose.linear() = R;
  ramp.pose.translation() = R * Eigen::Vector3d(0, 0, -0.5);
  scene.bodies.push_back(ramp);
  robot::ContactSurface top;
  top.name = "ramp_top";
  top.frame = "ramp";
  top.pose = Eigen::Isometry3d::Identity();
  top.pose.translation() = Eigen::Vector3d(0, 0, 0.5);
  top.half_x = 5;
  top.half_y = 5;
  top.friction = mu;
  scene.surfaces.push_back(top);
  scene.base_pose = Eigen::Isometry3d::Identity();
  scene.base_pose.linear() = R;
  scene.base_pose.translation() = R * Eigen::Vector3d(0, 0, 0.05);
  scene.initial_contacts.push_back({"Bottom", "ramp_top"});

  PlantSimulation sim(model, scene);
  // Rotating about +y by a positive angle tilts the ramp's +x end downward.
  const Eigen::Vector3d downhill = R * Eigen::Vector3d::UnitX();
  const Eigen::VectorXd none(0);
  // Let the contact settle, then measure.
  for (int k = 0; k < 200; ++k) sim.step(none);
  const Eigen::Vector3d p1 = sim.state().robot.base_position;
  const double v1 = sim.state().robot.base_linear_velocity.dot(downhill);
  const int steps = static_cast<int>(seconds * 1000);
  for (int k = 0; k < steps; ++k) sim.step(none);
  const double d = (sim.state().robot.base_position - p1).dot(downhill);
  return {d, 2.0 * (d - v1 * seconds) / (seconds * seconds)};
}

TEST(ContactModelTest, FrictionHoldsBelowTheFrictionAngleAndSlidesAbove) {
  const double mu = 0.5;
  // tan(0.35) = 0.365 < mu: sticks. The bristle springs deflect by m g sin / kt = 0.67 mm and
  // ring lightly, but nothing creeps: a regularised Coulomb law with a stable stiction velocity
  // (>= 0.05 m/s) would slide ~7 cm in these 2 s.
  const SlopeRun stick = slide(0.35, mu, 2.0);
  EXPECT_LT(std::abs(stick.displacement), 1e-3);
  // tan(0.6) = 0.684 > mu: slides at g (sin - mu cos).
  const double a = 9.81 * (std::sin(0.6) - mu * std::cos(0.6));
  const SlopeRun slip = slide(0.6, mu, 1.0);
  EXPECT_NEAR(slip.acceleration, a, 0.05 * a);
}

TEST(ContactModelTest, ShankCollisionBoxHitsAStairEdge) {
  const robot::RobotModel model = test::hrp2_model();
  PlantSimulation sim(model, test::hrp2_scene(model, "flat_ground"));
  // Standing on flat ground: only the soles touch anything.
  const ContactResult& standing = sim.contact_result();
  for (std::size_t l = 0; l < standing.links.size(); ++l) {
    EXPECT_FALSE(standing.links[l].in_contact) << sim.contact().collision_links()[l];
  }
  // A block whose -x face cuts 1 cm into the front of the right shank's collision cylinder
  // (radius 0.05 m, centred 0.145 m below the knee in the shank frame).
  const int shank = sim.robot().link_index("RLEG_LINK3");
  const Eigen::Vector3d c = sim.robot().link_pose(shank) * Eigen::Vector3d(0, 0, -0.145);
  robot::Scene stair = test::hrp2_scene(model, "flat_ground");
  robot::SceneBody step;
  step.name = "edge";
  step.half_extents = Eigen::Vector3d(0.2, 0.05, 0.05);
  step.pose = Eigen::Isometry3d::Identity();
  step.pose.translation() = Eigen::Vector3d(c.x() + 0.04 + 0.2, c.y(), c.z());
  stair.bodies.push_back(step);
  PlantSimulation hit(model, stair);
  const ContactResult& r = hit.contact_result();
  const auto& names = hit.contact().collision_links();
  bool shank_hit = false;
  for (std::size_t l = 0; l < names.size(); ++l) {
    if (names[l] == "RLEG_LINK3") {
      shank_hit = r.links[l].in_contact;
      // Pushed back out of the box through its -x face.
      EXPECT_LT(r.links[l].force.x(), 0.0);
    }
  }
  EXPECT_TRUE(shank_hit);
}

}  // namespace
}  // namespace mindstep::plant
