#include "robot/scene.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "fcl_shapes.h"
#include "robot/kinematics.h"
#include "support/shared_data.h"
#include "test_files.h"

namespace mindstep::robot {
namespace {

using test::error_of;
using test::ScratchDir;
using ::testing::HasSubstr;

RobotModel hrp2() { return load_robot(mindstep::test::source_dir() / "models/hrp2/robot.yaml"); }
std::filesystem::path scene_file(const std::string& name) {
  return mindstep::test::source_dir() / "models/scenes" / (name + ".yaml");
}
const std::vector<std::string> kScenes = {"flat_ground",       "stair",        "stair_close",
                                          "stair_kerb",        "three_stairs", "handrail_step",
                                          "handrail_high_step"};

struct Placed {
  RobotModel robot;
  Scene scene;
  KinematicTree tree;
  std::vector<Eigen::Isometry3d> poses;
  explicit Placed(const std::string& name)
      : robot(hrp2()),
        scene(load_scene(scene_file(name), robot)),
        tree(robot),
        poses(tree.num_links()) {
    tree.forward(scene.base_pose, tree.joint_vector(scene.posture), poses);
  }
  Eigen::Isometry3d robot_surface(const std::string& s) const {
    const ContactSurface& rs = robot.surface(s);
    return surface_in_world(rs, poses[tree.link_index(rs.frame)]);
  }
};

TEST(Scene, AllScenesLoadWithHalfSittingOnBothSoles) {
  const RobotModel robot = hrp2();
  for (const std::string& name : kScenes) {
    SCOPED_TRACE(name);
    const Scene s = load_scene(scene_file(name), robot);
    EXPECT_EQ(s.name, name);
    EXPECT_EQ(s.posture, robot.half_sitting);
    EXPECT_NEAR(s.base_pose.translation().z(), robot.half_sitting_base_height, 1e-12);
    ASSERT_EQ(s.initial_contacts.size(), 2u);
    EXPECT_EQ(s.initial_contacts[0].robot_surface, "LeftSole");
    EXPECT_EQ(s.initial_contacts[1].robot_surface, "RightSole");
    EXPECT_EQ(s.initial_contacts[0].scene_surface, "floor_top");
    for (const ContactSurface& c : s.surfaces) {
      EXPECT_GT(c.friction, 0.0) << c.name;
    }
  }
}

TEST(Scene, InitialContactsHoldGeometrically) {
  for (const std::string& name : kScenes) {
    SCOPED_TRACE(name);
    const Placed p(name);
    for (const InitialContact& c : p.scene.initial_contacts) {
      const Eigen::Isometry3d r = p.robot_surface(c.robot_surface);
      const Eigen::Isometry3d e = p.scene.surface_in_world(c.scene_surface);
      const Eigen::Vector3d local = e.inverse() * r.translation();
      EXPECT_NEAR(local.z(), 0.0, 1e-6);                                // on the plane
      EXPECT_LT((r.linear().col(2) + e.linear().col(2)).norm(), 1e-9);  // normals opposed
      const ContactSurface& es = p.scene.surface(c.scene_surface);
      for (const Eigen::Vector3d& corner : p.robot.surface(c.robot_surface).corners_in_frame()) {
        const Eigen::Vector3d w =
            e.inverse() *
            (p.poses[p.tree.link_index(p.robot.surface(c.robot_surface).frame)] * corner);
        EXPECT_LE(std::abs(w.x()), es.half_x);
        EXPECT_LE(std::abs(w.y()), es.half_y);
      }
    }
  }
}

TEST(Scene, InitialStateIsCollisionFree) {
  for (const std::string& name : kScenes) {
    SCOPED_TRACE(name);
    const Placed p(name);
    const auto shapes = collision_shapes(p.robot);
    for (const SceneBody& body : p.scene.bodies) {
      auto ob = test::fcl_object(body);
      for (const CollisionShape& s : shapes) {
        const Eigen::Isometry3d& link = p.poses[p.tree.link_index(s.link)];
        if (body.name == "floor") {
          // The soles rest on the floor: check penetration depth exactly instead of FCL's
          // tolerance-dependent touching test; everything else must clear it.
          const bool foot = s.link == "LLEG_LINK5" || s.link == "RLEG_LINK5";
          EXPECT_GE(test::bottom_of(s, link), foot ? -1e-6 : 0.01) << s.link;
          continue;
        }
        auto os = test::fcl_object(s, link);
        EXPECT_FALSE(test::intersect(os, ob)) << s.link << " hits " << body.name;
      }
    }
  }
}

TEST(Scene, CollisionCheckDetectsTheRobotInsideTheStep) {
  // Same check, robot moved 0.4 m forward: the feet and shins are inside the step.
  const RobotModel robot = hrp2();
  Scene s = load_scene(scene_file("stair"), robot);
  const KinematicTree tree(robot);
  std::vector<Eigen::Isometry3d> poses(tree.num_links());
  Eigen::Isometry3d base = s.base_pose;
  base.translation().x() += 0.4;
  tree.forward(base, tree.joint_vector(s.posture), poses);
  auto step = test::fcl_object(s.body("step"));
  auto foot = test::fcl_object(collision_shapes(robot, "LLEG_LINK5")[0],
                               poses[tree.link_index("LLEG_LINK5")]);
  EXPECT_TRUE(test::intersect(foot, step));
}

TEST(Scene, StairMatchesThePaperSetup) {
  const Placed p("stair");
  const Eigen::Isometry3d top = p.scene.surface_in_world("step_top");
  EXPECT_NEAR(top.translation().z(), 0.15, 1e-12);  // step height
  const SceneBody& step = p.scene.body("step");
  EXPECT_NEAR(step.pose.translation().z() + step.half_extents.z(), 0.15, 1e-12);
  const ContactSurface& sole = p.robot.surface("LeftSole");
  EXPECT_GT(2.0 * p.scene.surface("step_top").half_x, 2.0 * (2.0 * sole.half_x));  // > 2 feet deep
  // Toe-to-step distance 0.25-0.30 m.
  const double toe = p.robot_surface("LeftSole").translation().x() + sole.half_x;
  const double face = step.pose.translation().x() - step.half_extents.x();
  std::cout << "stair: toe x " << toe << " m, step face x " << face << " m, gap " << face - toe
            << " m\n";
  EXPECT_GE(face - toe, 0.25);
  EXPECT_LE(face - toe, 0.30);
  // Goal: both soles on the step top, fully supported.
  ASSERT_EQ(p.scene.goal_contacts.size(), 2u);
  for (const GoalContact& g : p.scene.goal_contacts) {
    const Eigen::Isometry3d r = p.scene.goal_robot_surface_pose(g);
    EXPECT_NEAR(r.translation().z(), 0.15, 1e-12);
    EXPECT_TRUE((r.linear().col(2)).isApprox(-Eigen::Vector3d::UnitZ(), 1e-12));
    EXPECT_TRUE((r.linear().col(0)).isApprox(Eigen::Vector3d::UnitX(), 1e-12));
    EXPECT_GT(r.translation().x() - sole.half_x, face);
  }
}

// Swept check of the paper's default way-point (eq. 8) for the first foot: the sole (level, as
// the controller keeps it) moves on the straight line from its start to P_w. Returns the first
// fraction of the segment at which the foot box meets the step, or -1 when it clears it.
double first_hit_on_default_path(const std::string& scene_name, double h) {
  const Placed p(scene_name);
  const GoalContact& goal = p.scene.goal_contacts.at(0);  // LeftSole
  const Eigen::Isometry3d start = p.robot_surface(goal.robot_surface);
  const Eigen::Isometry3d target = p.scene.goal_robot_surface_pose(goal);
  const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
  // P_s projected on the (horizontal) goal plane, then eq. (8) with v = z.
  Eigen::Vector3d psg = start.translation();
  psg.z() = target.translation().z();
  const Eigen::Vector3d pw = target.translation() - 0.5 * (target.translation() - psg) + h * z;
  const CollisionShape foot = collision_shapes(p.robot, "LLEG_LINK5")[0];
  const Eigen::Isometry3d foot_link = p.poses[p.tree.link_index("LLEG_LINK5")];
  auto step = test::fcl_object(p.scene.body(p.scene.surface(goal.scene_surface).frame));
  for (int i = 0; i <= 200; ++i) {
    const double s = i / 200.0;
    Eigen::Isometry3d moved = foot_link;
    moved.translation() += s * (pw - start.translation());
    auto o = test::fcl_object(foot, moved);
    if (test::intersect(o, step)) {
      return s;
    }
  }
  return -1.0;
}

TEST(Scene, DefaultWaypointClearsTheStairButMeetsTheCloseStairFace) {
  // A straight-line sweep of the foot box only: in closed loop the foot meeting the face slides
  // up it (models/README.md); the stall of Figure 9 is on stair_kerb.
  // h: default step height of the way-point heuristic; the design holds over 0.05-0.15 m.
  for (const double h : {0.05, 0.10, 0.15}) {
    SCOPED_TRACE(h);
    EXPECT_LT(first_hit_on_default_path("stair", h), 0.0);
    const double hit = first_hit_on_default_path("stair_close", h);
    std::cout << "stair_close, h = " << h << " m: default path meets the step at " << hit
              << " of the way\n";
    EXPECT_GT(hit, 0.0);
  }
  const Placed p("stair_close");
  EXPECT_NEAR(p.scene.surface_in_world("step_top").translation().z(), 0.20, 1e-12);
}

TEST(Scene, HandrailIsWithinReachOfTheLeftPalm) {
  const Placed p("handrail_step");
  const Eigen::Isometry3d rail = p.scene.surface_in_world("rail_top");
  EXPECT_NEAR(rail.translation().z(), 0.80, 1e-12);
  EXPECT_NEAR(p.scene.surface_in_world("step_top").translation().z(), 0.30, 1e-12);
  // Shoulder to the nearest rail-top point vs the arm's reach (upper arm + forearm + palm centre).
  const Eigen::Vector3d shoulder = p.poses[p.tree.link_index("LARM_LINK0")].translation();
  Eigen::Vector3d local = rail.inverse() * shoulder;
  local.x() = std::clamp(local.x(), -p.scene.surface("rail_top").half_x,
                         p.scene.surface("rail_top").half_x);
  local.y() = std::clamp(local.y(), -p.scene.surface("rail_top").half_y,
                         p.scene.surface("rail_top").half_y);
  local.z() = 0.0;
  const double distance = (rail * local - shoulder).norm();
  std::cout << "handrail_step: shoulder to rail top " << distance << " m\n";
  EXPECT_LT(distance, 0.25 + 0.25 + 0.065);
}

// ---- bad input ---------------------------------------------------------------------------

const char* kGood = R"(name: s
bodies:
  - {name: floor, half_extents: [1, 1, 0.05], pose: {xyz: [0, 0, -0.05]}, rgb: [0.5, 0.5, 0.5]}
  - {name: box, half_extents: [0.1, 0.1, 0.1], pose: {xyz: [1, 0, 0.1]}}
surfaces:
  - {name: floor_top, body: floor, pose: {xyz: [0, 0, 0.05]}, half_x: 1, half_y: 1, friction: 0.7}
robot:
  base_pose: {xyz: [0, 0, 0.648702]}
  posture: half_sitting
  contacts:
    - {robot: LeftSole, scene: floor_top}
)";

std::string variant(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

TEST(SceneLoader, GoodMinimalSceneLoads) {
  ScratchDir dir;
  const Scene s = load_scene(dir.write("s.yaml", kGood), hrp2());
  EXPECT_EQ(s.bodies.size(), 2u);
  EXPECT_TRUE(s.bodies[1].rgb.isApprox(Eigen::Vector3d::Constant(0.7)));  // default colour
  EXPECT_TRUE(s.goal_contacts.empty());
}

TEST(SceneLoader, MisspelledKeyIsNamedWithItsPath) {
  ScratchDir dir;
  const auto f = dir.write("stair.yaml",
                           variant(kGood, "{name: box, half_extents", "{name: box, halfextents"));
  EXPECT_THAT(error_of([&] { load_scene(f, hrp2()); }),
              HasSubstr("stair.yaml: bodies[1].halfextents (line 4): unknown key (expected one of: "
                        "name, half_extents, pose, rgb)"));
}

TEST(SceneLoader, BadInputsGiveTheirErrors) {
  ScratchDir dir;
  const RobotModel robot = hrp2();
  const std::vector<std::pair<std::string, std::string>> cases = {
      {variant(kGood, "body: floor,", "body: flor,"),
       "surfaces[0].body (line 6): unknown body 'flor'"},
      {variant(kGood, "[0.1, 0.1, 0.1]", "[0.1, 0, 0.1]"),
       "bodies[1].half_extents (line 4): half extents must be positive"},
      {variant(kGood, "half_x: 1,", "half_x: -1,"),
       "surfaces[0].half_x (line 6): expected a positive number"},
      {variant(kGood, "friction: 0.7", "friction: 0"),
       "surfaces[0].friction (line 6): expected a positive number"},
      {variant(kGood, "robot: LeftSole", "robot: LeftFoot"),
       "robot '" + robot.name + "' has no surface 'LeftFoot'"},
      {variant(kGood, "scene: floor_top", "scene: ceiling"), "unknown scene surface 'ceiling'"},
      {variant(kGood, "posture: half_sitting", "posture: crouching"),
       "robot.posture (line 9): expected \"half_sitting\""},
      {variant(kGood, "posture: half_sitting", "posture: {LLEG_JOINT9: 0}"),
       "'LLEG_JOINT9' is not an actuated joint"},
      {variant(kGood, "posture: half_sitting", "posture: {CHEST_JOINT0: 0}"),
       "actuated joint 'CHEST_JOINT1' has no value"},
      {variant(kGood, "rgb: [0.5, 0.5, 0.5]", "rgb: [0.5, 1.5, 0.5]"),
       "colour components must lie in [0, 1]"},
      {variant(kGood, "name: box,", "name: floor,"), "duplicate body name 'floor'"},
      {variant(kGood, "    - {robot: LeftSole, scene: floor_top}\n",
               "    - {robot: LeftSole, scene: floor_top}\n    - {robot: LeftSole, scene: "
               "floor_top}\n"),
       "robot surface 'LeftSole' is already in contact"},
      {std::string(kGood) +
           "goal:\n  contacts:\n    - {robot: LeftSole, scene: floor_top, xy: [2, 0]}\n",
       "goal.contacts[0].xy (line 14): position lies outside scene surface 'floor_top'"},
      {variant(kGood, "robot:\n", "robots:\n"), "robots (line 7): unknown key"},
  };
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const auto f = dir.write("bad" + std::to_string(i) + ".yaml", cases[i].first);
    const std::string msg = error_of([&] { load_scene(f, robot); });
    EXPECT_THAT(msg, HasSubstr("bad" + std::to_string(i) + ".yaml: ")) << "case " << i;
    EXPECT_THAT(msg, HasSubstr(cases[i].second)) << "case " << i;
  }
  EXPECT_THAT(error_of([&] { load_scene(dir.path() / "missing.yaml", robot); }),
              HasSubstr("missing.yaml: cannot open file"));
}

TEST(SceneLoader, HalfSittingNeedsARobotManifest) {
  ScratchDir dir;
  const auto f = dir.write("s.yaml", kGood);
  RobotModel bare =
      load_robot_urdf(mindstep::test::source_dir() / "models/hrp2/hrp2.urdf", hrp2().surfaces);
  EXPECT_TRUE(bare.half_sitting.empty());
  EXPECT_THAT(error_of([&] { load_scene(f, bare); }),
              HasSubstr("robot.posture (line 9): robot 'hrp2' has no half-sitting posture"));
}

}  // namespace
}  // namespace mindstep::robot
