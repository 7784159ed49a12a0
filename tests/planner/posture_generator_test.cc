// The posture generator on the project's scenes, every result checked independently of the
// generator's own residuals: contact placement by fresh forward kinematics, static equilibrium
// re-solved by NNLS over the friction-pyramid edges at the returned posture, FCL distances
// recomputed on fresh FCL objects, joint limits against the URDF.
#include "planner/posture_generator.h"

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/distance.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <set>

#include "nnls.h"
#include "robot/collision_geometry.h"
#include "support/shared_data.h"

namespace mindstep::planner {
namespace {

robot::RobotModel load_hrp2() {
  return robot::load_robot(mindstep::test::source_dir() / "models/hrp2/robot.yaml");
}

std::shared_ptr<fcl::CollisionGeometryd> geometry(const robot::CollisionShape& s) {
  if (s.type == robot::CollisionShape::Type::Box) {
    return std::make_shared<fcl::Boxd>(2.0 * s.half_extents);
  }
  if (s.type == robot::CollisionShape::Type::Cylinder) {
    return std::make_shared<fcl::Cylinderd>(s.radius, s.length);
  }
  return std::make_shared<fcl::Sphered>(s.radius);
}

/// Distance when apart; -1 when the shapes intersect (the tests only need the sign then).
double fcl_distance(const std::shared_ptr<fcl::CollisionGeometryd>& a, const Eigen::Isometry3d& pa,
                    const std::shared_ptr<fcl::CollisionGeometryd>& b,
                    const Eigen::Isometry3d& pb) {
  fcl::DistanceRequestd request;
  request.distance_tolerance = 1e-10;
  fcl::DistanceResultd result;
  fcl::distance(a.get(), fcl::Transform3d(pa.matrix()), b.get(), fcl::Transform3d(pb.matrix()),
                request, result);
  return result.min_distance > 0.0 ? result.min_distance : -1.0;
}

struct Check {
  double position = 0.0, normal_dot = -1.0, yaw = 0.0;  // worst over contacts
  double nnls_force = 0.0, nnls_moment = 0.0;           // NNLS wrench residual, N and N·m
  double min_distance = 1e9;
  double joint_limit = 0.0;
};

/// Recomputes every constraint from the posture alone.
Check check(const robot::RobotModel& model, const robot::Scene& scene,
            const std::vector<Contact>& contacts, const Posture& posture) {
  Check c;
  robot::KinematicTree tree(model);
  std::vector<Eigen::Isometry3d> poses(tree.num_links());
  tree.forward(posture.base, posture.joints, poses);
  // Wrench basis: 4 corners x 4 pyramid edges per contact, moments about the world origin.
  Eigen::MatrixXd a(6, static_cast<Eigen::Index>(16 * contacts.size()));
  Eigen::Index col = 0;
  std::set<std::pair<std::string, std::string>> touching;
  for (const Contact& k : contacts) {
    const robot::ContactSurface& rs = model.surface(k.robot_surface);
    const Eigen::Isometry3d surface = poses[tree.link_index(rs.frame)] * rs.pose;
    const Eigen::Isometry3d sf = scene.surface_in_world(k.scene_surface);
    const Eigen::Vector3d target = sf * Eigen::Vector3d(k.position.x(), k.position.y(), 0.0);
    c.position = std::max(c.position, (surface.translation() - target).norm());
    c.normal_dot = std::max(c.normal_dot, surface.linear().col(2).dot(sf.linear().col(2)));
    // In-plane yaw: the robot x axis in the scene frame, against the requested yaw.
    const Eigen::Vector3d x_in_scene = sf.linear().transpose() * surface.linear().col(0);
    const double yaw = std::atan2(x_in_scene.y(), x_in_scene.x());
    c.yaw = std::max(c.yaw, std::abs(std::remainder(yaw - k.yaw, 2.0 * M_PI)));
    const double mu = scene.surface(k.scene_surface).friction;
    const Eigen::Vector3d n = sf.linear().col(2), tx = sf.linear().col(0), ty = sf.linear().col(1);
    const Eigen::Vector3d edges[4] = {(n + mu * tx).normalized(), (n - mu * tx).normalized(),
                                      (n + mu * ty).normalized(), (n - mu * ty).normalized()};
    for (const Eigen::Vector3d& corner : rs.corners_in_frame()) {
      const Eigen::Vector3d p = poses[tree.link_index(rs.frame)] * corner;
      for (const Eigen::Vector3d& e : edges) {
        a.col(col).head<3>() = e;
        a.col(col).tail<3>() = p.cross(e);
        ++col;
      }
    }
    touching.insert({rs.frame, scene.surface(k.scene_surface).frame});
  }
  const Eigen::Vector3d weight(0.0, 0.0, tree.total_mass() * 9.81);
  Eigen::VectorXd b(6);
  b.head<3>() = weight;
  b.tail<3>() = tree.center_of_mass(poses).cross(weight);
  const Eigen::VectorXd w = test::nnls(a, b);
  const Eigen::VectorXd r = a * w - b;
  c.nnls_force = r.head<3>().norm();
  c.nnls_moment = r.tail<3>().norm();

  const auto shapes = robot::collision_shapes(model);
  for (const robot::CollisionShape& s : shapes) {
    const Eigen::Isometry3d ps = poses[tree.link_index(s.link)] * s.origin;
    for (const robot::SceneBody& body : scene.bodies) {
      if (touching.count({s.link, body.name}) != 0) {
        continue;
      }
      c.min_distance =
          std::min(c.min_distance,
                   fcl_distance(geometry(s), ps,
                                std::make_shared<fcl::Boxd>(2.0 * body.half_extents), body.pose));
    }
    for (const auto& [la, lb] : model.self_collision_pairs) {
      if (s.link != la) {
        continue;
      }
      for (const robot::CollisionShape& o : shapes) {
        if (o.link == lb) {
          c.min_distance =
              std::min(c.min_distance, fcl_distance(geometry(s), ps, geometry(o),
                                                    poses[tree.link_index(o.link)] * o.origin));
        }
      }
    }
  }
  for (std::size_t j = 0; j < model.actuated_joints.size(); ++j) {
    const robot::JointInfo& info = model.joint(model.actuated_joints[j]);
    const double v = posture.joints[static_cast<Eigen::Index>(j)];
    c.joint_limit = std::max({c.joint_limit, info.lower - v, v - info.upper});
  }
  return c;
}

void expect_valid(const PostureResult& result, const Check& c) {
  EXPECT_TRUE(result.feasible) << result.solver_report;
  EXPECT_LT(c.position, 1e-3);
  EXPECT_LT(c.normal_dot, -0.9999);
  EXPECT_LT(c.yaw, 1e-2);
  EXPECT_LT(c.nnls_force, 1.0);
  EXPECT_LT(c.nnls_moment, 0.5);
  // Collision-free. The 0.02 m margin is a penalty and can be partly given up where a limb must
  // sit near a surface (the wrist above the rail when the palm presses on it).
  EXPECT_GT(c.min_distance, 0.0);
  EXPECT_LE(c.joint_limit, 1e-9);
  // The generator's own report agrees with the independent recomputation.
  EXPECT_NEAR(result.residuals.min_distance, c.min_distance, 1e-5);
  EXPECT_LT(result.residuals.torque_limit, 1.0);
  EXPECT_LT(result.residuals.friction_violation, 1e-6);
}

class PostureGeneratorTest : public ::testing::Test {
 protected:
  robot::RobotModel model = load_hrp2();
  robot::Scene scene(const std::string& name) {
    return robot::load_scene(mindstep::test::source_dir() / ("models/scenes/" + name + ".yaml"),
                             model);
  }
};

TEST_F(PostureGeneratorTest, DoubleSupportOnFlatGroundIsNearHalfSitting) {
  const robot::Scene s = scene("flat_ground");
  const PostureGenerator gen(model, s);
  const std::vector<Contact> contacts{{"LeftSole", "floor_top", {0.0195, 0.095}, 0.0},
                                      {"RightSole", "floor_top", {0.0195, -0.095}, 0.0}};
  const PostureResult r = gen.solve(contacts);
  expect_valid(r, check(model, s, contacts, r.posture));
  // Half-sitting already realizes this state: the solution stays close to it.
  EXPECT_LT((r.posture.joints - model.half_sitting_vector()).cwiseAbs().maxCoeff(), 0.05);
  EXPECT_NEAR(r.posture.base.translation().z(), model.half_sitting_base_height, 0.01);
}

TEST_F(PostureGeneratorTest, RightFootOnTheStair) {
  const robot::Scene s = scene("stair");
  const PostureGenerator gen(model, s);
  const std::vector<Contact> contacts{{"LeftSole", "floor_top", {0.0195, 0.095}, 0.0},
                                      {"RightSole", "step_top", {-0.12, -0.095}, 0.0}};
  const PostureResult r = gen.solve(contacts);
  expect_valid(r, check(model, s, contacts, r.posture));
}

TEST_F(PostureGeneratorTest, TurnedFootStepOnFlatGround) {
  const robot::Scene s = scene("flat_ground");
  const PostureGenerator gen(model, s);
  const std::vector<Contact> contacts{{"LeftSole", "floor_top", {0.0195, 0.095}, 0.0},
                                      {"RightSole", "floor_top", {0.12, -0.13}, -0.3}};
  const PostureResult r = gen.solve(contacts);
  expect_valid(r, check(model, s, contacts, r.posture));
}

TEST_F(PostureGeneratorTest, SingleSupportPutsTheCoMOverTheFoot) {
  const robot::Scene s = scene("flat_ground");
  const PostureGenerator gen(model, s);
  const std::vector<Contact> contacts{{"LeftSole", "floor_top", {0.0195, 0.095}, 0.0}};
  const PostureResult r = gen.solve(contacts);
  expect_valid(r, check(model, s, contacts, r.posture));
  robot::KinematicTree tree(model);
  std::vector<Eigen::Isometry3d> poses(tree.num_links());
  tree.forward(r.posture.base, r.posture.joints, poses);
  const Eigen::Vector3d com = tree.center_of_mass(poses);
  EXPECT_NEAR(com.x(), 0.0195, 0.115);
  EXPECT_NEAR(com.y(), 0.095, 0.07);
}

// The stair's second weight shift (Figure 5, before the right foot leaves the floor): the left
// sole on the step carries everything, the right sole stays on the floor with no load, so the
// controller can move the CoM there with both feet down. From the double-support posture the CoM
// travels ~0.4 m forward and 0.15 m up the step.
TEST_F(PostureGeneratorTest, WeightShiftOntoTheStepKeepsTheRearFootDown) {
  const robot::Scene s = scene("stair");
  const PostureGenerator gen(model, s);
  const Contact rear{"RightSole", "floor_top", {0.0195, -0.095}, 0.0};
  const Contact front{"LeftSole", "step_top", {-0.12, 0.095}, 0.0};
  const PostureResult both = gen.solve({rear, front});
  ASSERT_TRUE(both.feasible) << both.solver_report;
  const PostureResult r = gen.solve({front, rear}, both.posture, {true, false}, true);
  std::cout << r.solver_report << "\n";
  const Check kinematic = check(model, s, {front, rear}, r.posture);  // both feet in place
  const Check statics = check(model, s, {front}, r.posture);          // the front one holds
  EXPECT_TRUE(r.feasible) << r.solver_report;
  EXPECT_LT(kinematic.position, 1e-3);
  EXPECT_LT(kinematic.normal_dot, -0.9999);
  EXPECT_LT(statics.nnls_force, 1.0);
  EXPECT_LT(statics.nnls_moment, 0.5);
  EXPECT_GT(kinematic.min_distance, 0.0);
  EXPECT_LE(kinematic.joint_limit, 1e-9);
  // The rear sole carries nothing in the generator's own forces either.
  for (const CornerForce& f : r.forces) {
    if (f.contact == 1) {
      EXPECT_EQ(f.force.norm(), 0.0);
    }
  }
  // CoM at least support_margin inside the front sole (x in [0.415, 0.645], y in [0.025, 0.165]).
  robot::KinematicTree tree(model);
  std::vector<Eigen::Isometry3d> poses(tree.num_links());
  tree.forward(r.posture.base, r.posture.joints, poses);
  const Eigen::Vector3d com = tree.center_of_mass(poses);
  std::cout << "CoM " << com.transpose() << "\n";
  const double margin =
      std::min({com.x() - 0.415, 0.645 - com.x(), com.y() - 0.025, 0.165 - com.y()});
  EXPECT_GT(margin, 0.01) << com.transpose();
}

// The planner's CoM lead (com_target) and pelvis-yaw pull (weight_base_yaw) on the stair's first
// weight shift: the left sole lifts off the floor, the right one holds. Pulled over a point 4 cm
// ahead of the right sole's centre, the CoM ends nearer that point than the default shift's CoM,
// and still inside the sole (the equilibrium holds, checked independently); with the yaw pull
// the base faces the heading.
TEST_F(PostureGeneratorTest, WeightShiftWithACoMTargetAndTheBaseYawPull) {
  const robot::Scene s = scene("stair");
  PostureGeneratorConfig cfg;
  cfg.weight_base_yaw = 10.0;
  const PostureGenerator gen(model, s, cfg);
  const Contact stance{"RightSole", "floor_top", {0.0195, -0.095}, 0.0};
  const Contact freed{"LeftSole", "floor_top", {0.0195, 0.095}, 0.0};
  const Eigen::Vector3d target(0.0595, -0.085, std::numeric_limits<double>::quiet_NaN());
  const PostureResult plain = gen.solve({stance, freed}, gen.reference(), {true, false}, true);
  const PostureResult led =
      gen.solve({stance, freed}, gen.reference(), {true, false}, true, target);
  ASSERT_TRUE(plain.feasible) << plain.solver_report;
  ASSERT_TRUE(led.feasible) << led.solver_report;
  const Check kinematic = check(model, s, {stance, freed}, led.posture);
  const Check statics = check(model, s, {stance}, led.posture);
  EXPECT_LT(kinematic.position, 1e-3);
  EXPECT_LT(statics.nnls_force, 1.0);
  EXPECT_LT(statics.nnls_moment, 0.5);
  robot::KinematicTree tree(model);
  std::vector<Eigen::Isometry3d> poses(tree.num_links());
  auto com_of = [&](const Posture& p) {
    tree.forward(p.base, p.joints, poses);
    return tree.center_of_mass(poses);
  };
  const Eigen::Vector2d c_plain = com_of(plain.posture).head<2>();
  const Eigen::Vector2d c_led = com_of(led.posture).head<2>();
  std::cout << "CoM plain " << c_plain.transpose() << ", led " << c_led.transpose() << "\n";
  EXPECT_LT((c_led - target.head<2>()).norm(), 0.5 * (c_plain - target.head<2>()).norm());
  EXPECT_GT(c_led.x() - 0.0195, 0.02);
  const Eigen::Vector3d x = led.posture.base.linear().col(0);
  EXPECT_LT(std::abs(std::atan2(x.y(), x.x())), 0.05);
}

TEST_F(PostureGeneratorTest, UnreachablePlacementIsReportedInfeasible) {
  const robot::Scene s = scene("flat_ground");
  const PostureGenerator gen(model, s);
  const std::vector<Contact> contacts{{"LeftSole", "floor_top", {0.0, 0.095}, 0.0},
                                      {"RightSole", "floor_top", {1.5, -0.095}, 0.0}};
  const PostureResult r = gen.solve(contacts);
  EXPECT_FALSE(r.feasible);
  EXPECT_GT(r.residuals.contact_position, 0.05);
  const Check c = check(model, s, contacts, r.posture);
  EXPECT_NEAR(c.position, r.residuals.contact_position, 1e-9);
}

TEST_F(PostureGeneratorTest, LeftPalmOnTheHandrail) {
  const robot::Scene s = scene("handrail_step");
  const PostureGenerator gen(model, s);
  // Palm pressing down on the rail 0.2 m in front of the robot; the palm's x axis (the hand's
  // link z, towards the wrist) points backwards, i.e. the arm reaches forward.
  const std::vector<Contact> contacts{{"LeftSole", "floor_top", {0.0195, 0.095}, 0.0},
                                      {"RightSole", "floor_top", {0.0195, -0.095}, 0.0},
                                      {"LeftPalm", "rail_top", {-0.3, 0.0}, M_PI}};
  const PostureResult r = gen.solve(contacts);
  expect_valid(r, check(model, s, contacts, r.posture));
}

TEST_F(PostureGeneratorTest, RejectsBadContactStates) {
  const robot::Scene s = scene("flat_ground");
  const PostureGenerator gen(model, s);
  EXPECT_THROW(gen.solve({}), std::invalid_argument);
  EXPECT_THROW(gen.solve({{"NoSuchSurface", "floor_top", {0, 0}, 0}}), std::invalid_argument);
  EXPECT_THROW(gen.solve({{"LeftSole", "no_such_top", {0, 0}, 0}}), std::invalid_argument);
  EXPECT_THROW(
      gen.solve({{"LeftSole", "floor_top", {0, 0}, 0}, {"LeftSole", "floor_top", {0, 0.2}, 0}}),
      std::invalid_argument);
  Posture bad = gen.reference();
  bad.joints.resize(3);
  EXPECT_THROW(gen.solve({{"LeftSole", "floor_top", {0, 0}, 0}}, bad), std::invalid_argument);
  PostureGeneratorConfig config;
  config.collision_margin = -0.1;
  EXPECT_THROW(PostureGenerator(model, s, config), std::invalid_argument);
}

}  // namespace
}  // namespace mindstep::planner
