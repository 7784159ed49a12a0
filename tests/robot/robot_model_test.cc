#include "robot/robot_model.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <string>
#include <vector>

#include "robot/collision_geometry.h"
#include "support/shared_data.h"
#include "test_files.h"

namespace mindstep::robot {
namespace {

using test::error_of;
using test::read_file;
using test::ScratchDir;
using ::testing::HasSubstr;

std::filesystem::path manifest() { return mindstep::test::source_dir() / "models/hrp2/robot.yaml"; }

// HRP2_FACTS.md §2, typed in independently of models/hrp2/hrp2_params.yaml: name, lower, upper,
// half-sitting, in the documented wire order CHEST, HEAD, LARM, RARM, LLEG, RLEG.
struct FactJoint {
  const char* name;
  double lower, upper, half_sitting;
};
const std::vector<FactJoint> kFacts = {
    {"CHEST_JOINT0", -0.785398, 0.785398, 0},
    {"CHEST_JOINT1", -0.0872665, 1.0472, 0},
    {"HEAD_JOINT0", -0.785398, 0.78539, 0},
    {"HEAD_JOINT1", -0.523599, 0.785398, 0},
    {"LARM_JOINT0", -3.14159, 1.0472, 0.261799},
    {"LARM_JOINT1", -0.174533, 1.65806, 0.17453},
    {"LARM_JOINT2", -1.6057, 1.6057, 0},
    {"LARM_JOINT3", -2.3911, 0.0349066, -0.523599},
    {"LARM_JOINT4", -1.6057, 1.6057, 0},
    {"LARM_JOINT5", -1.6057, 1.6057, 0},
    {"LARM_JOINT6", -1, 1, 0.1},
    {"RARM_JOINT0", -3.14159, 1.0472, 0.261799},
    {"RARM_JOINT1", -1.65806, 0.174533, -0.17453},
    {"RARM_JOINT2", -1.6057, 1.6057, 0},
    {"RARM_JOINT3", -2.3911, 0.0349066, -0.523599},
    {"RARM_JOINT4", -1.6057, 1.6057, 0},
    {"RARM_JOINT5", -1.6057, 1.6057, 0},
    {"RARM_JOINT6", -1, 1, 0.1},
    {"LLEG_JOINT0", -0.523599, 0.785398, 0},
    {"LLEG_JOINT1", -0.349066, 0.610865, 0},
    {"LLEG_JOINT2", -2.18166, 0.733038, -0.453786},
    {"LLEG_JOINT3", -0.0349066, 2.61799, 0.872665},
    {"LLEG_JOINT4", -1.309, 0.733038, -0.418879},
    {"LLEG_JOINT5", -0.610865, 0.349066, 0},
    {"RLEG_JOINT0", -0.785398, 0.523599, 0},
    {"RLEG_JOINT1", -0.610865, 0.349066, 0},
    {"RLEG_JOINT2", -2.18166, 0.733038, -0.453786},
    {"RLEG_JOINT3", -0.0349066, 2.61799, 0.872665},
    {"RLEG_JOINT4", -1.309, 0.733038, -0.418879},
    {"RLEG_JOINT5", -0.349066, 0.610865, 0},
};

TEST(Hrp2Model, ThirtyActuatedJointsInDocumentedOrderWithFactLimits) {
  const RobotModel m = load_robot(manifest());
  EXPECT_EQ(m.name, "hrp2");
  EXPECT_EQ(m.root_link(), "WAIST");
  ASSERT_EQ(m.actuated_joints.size(), kFacts.size());
  ASSERT_EQ(m.actuated_joints.size(), 30u);
  for (std::size_t i = 0; i < kFacts.size(); ++i) {
    SCOPED_TRACE(kFacts[i].name);
    EXPECT_EQ(m.actuated_joints[i], kFacts[i].name);
    const JointInfo& j = m.joint(kFacts[i].name);
    EXPECT_EQ(j.type, JointInfo::Type::Revolute);
    EXPECT_DOUBLE_EQ(j.lower, kFacts[i].lower);
    EXPECT_DOUBLE_EQ(j.upper, kFacts[i].upper);
    EXPECT_GT(j.effort, 0.0);
    EXPECT_GT(j.velocity, 0.0);
    EXPECT_GE(j.damping, 0.0);
    EXPECT_FALSE(j.mimic.has_value());
    EXPECT_DOUBLE_EQ(m.half_sitting.at(kFacts[i].name), kFacts[i].half_sitting);
    EXPECT_EQ(m.actuated_index(kFacts[i].name), i);
  }
  EXPECT_DOUBLE_EQ(m.half_sitting_base_height, 0.648702);
  // 36 DOF = 30 joints + the 6-DOF floating base; no fixed joints in this model.
  EXPECT_EQ(m.joints.size(), 30u);
}

TEST(Hrp2Model, EffortLimitsMatchTheDocumentedClasses) {
  const RobotModel m = load_robot(manifest());
  for (const char* side : {"L", "R"}) {
    const std::string leg = std::string(side) + "LEG_JOINT";
    const std::string arm = std::string(side) + "ARM_JOINT";
    for (int k : {2, 3}) {  // hip pitch, knee: 150-300 N·m for a 58 kg robot
      const double e = m.joint(leg + std::to_string(k)).effort;
      EXPECT_GE(e, 150.0);
      EXPECT_LE(e, 300.0);
    }
    for (int k : {4, 5}) {  // ankle: 100-200 N·m
      const double e = m.joint(leg + std::to_string(k)).effort;
      EXPECT_GE(e, 100.0);
      EXPECT_LE(e, 200.0);
    }
    for (int k = 0; k <= 5; ++k) {  // arm joints: 30-80 N·m
      const double e = m.joint(arm + std::to_string(k)).effort;
      EXPECT_GE(e, 30.0);
      EXPECT_LE(e, 80.0);
    }
  }
}

TEST(Hrp2Model, TotalMassIs58Kg) {
  const RobotModel m = load_robot(manifest());
  EXPECT_NEAR(m.total_mass(), 58.0, 1e-9);
}

TEST(Hrp2Model, EveryLinkInertiaIsPhysicallyValid) {
  const RobotModel m = load_robot(manifest());
  std::vector<urdf::LinkSharedPtr> links;
  m.urdf->getLinks(links);
  ASSERT_EQ(links.size(), 31u);
  for (const auto& l : links) {
    SCOPED_TRACE(l->name);
    ASSERT_TRUE(l->inertial);
    const auto& in = *l->inertial;
    EXPECT_GT(in.mass, 0.0);
    Eigen::Matrix3d I;
    I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    const Eigen::Vector3d ev = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I).eigenvalues();
    EXPECT_GT(ev.minCoeff(), 0.0);
    // Triangle inequality of principal moments (true for every real mass distribution).
    EXPECT_LE(ev[2], ev[0] + ev[1] + 1e-15);
  }
}

TEST(Hrp2Model, EveryMassiveLinkHasAPrimitiveCollisionShape) {
  const RobotModel m = load_robot(manifest());
  std::vector<urdf::LinkSharedPtr> links;
  m.urdf->getLinks(links);
  for (const auto& l : links) {
    SCOPED_TRACE(l->name);
    if (!l->inertial || l->inertial->mass <= 0.0) {
      continue;
    }
    const auto shapes = collision_shapes(m, l->name);
    ASSERT_FALSE(shapes.empty());
    for (const auto& s : shapes) {
      EXPECT_NE(s.type, CollisionShape::Type::Mesh);
      // The inertial origin is the primitive's centre (the mass shape is the collision shape).
      const auto& c = l->inertial->origin.position;
      EXPECT_LT((s.origin.translation() - Eigen::Vector3d(c.x, c.y, c.z)).norm(), 1e-12);
    }
  }
}

TEST(Hrp2Model, SurfacesAreOnTheirLinks) {
  const RobotModel m = load_robot(manifest());
  const std::vector<std::pair<std::string, std::string>> expected = {
      {"LeftSole", "LLEG_LINK5"},  {"RightSole", "RLEG_LINK5"},   {"LeftPalm", "LARM_LINK5"},
      {"RightPalm", "RARM_LINK5"}, {"LeftForearm", "LARM_LINK3"}, {"RightForearm", "RARM_LINK3"}};
  ASSERT_EQ(m.surfaces.size(), expected.size());
  for (const auto& [name, link] : expected) {
    const ContactSurface& s = m.surface(name);
    EXPECT_EQ(s.frame, link);
    EXPECT_GT(s.half_x, 0.0);
    EXPECT_GT(s.half_y, 0.0);
  }
  // Soles: 0.23 x 0.14 m, normal pointing down out of the foot (-z of the foot link).
  const ContactSurface& sole = m.surface("LeftSole");
  EXPECT_DOUBLE_EQ(sole.half_x, 0.115);
  EXPECT_DOUBLE_EQ(sole.half_y, 0.07);
  EXPECT_TRUE(sole.normal_in_frame().isApprox(-Eigen::Vector3d::UnitZ(), 1e-12));
  // Palm and forearm surfaces lie on the -x faces of their boxes, normals pointing out (-x).
  for (const char* name : {"LeftPalm", "RightPalm", "LeftForearm", "RightForearm"}) {
    const ContactSurface& s = m.surface(name);
    EXPECT_TRUE(s.normal_in_frame().isApprox(-Eigen::Vector3d::UnitX(), 1e-12)) << name;
    const auto shapes = collision_shapes(m, s.frame);
    ASSERT_EQ(shapes.size(), 1u);
    ASSERT_EQ(shapes[0].type, CollisionShape::Type::Box);
    const Eigen::Vector3d face =
        shapes[0].origin.translation() - shapes[0].half_extents.x() * Eigen::Vector3d::UnitX();
    EXPECT_NEAR(s.pose.translation().x(), face.x(), 1e-12) << name;
    for (const Eigen::Vector3d& c : s.corners_in_frame()) {  // rectangle within the face
      EXPECT_LE(std::abs(c.y() - face.y()), shapes[0].half_extents.y() + 1e-12) << name;
      EXPECT_LE(std::abs(c.z() - face.z()), shapes[0].half_extents.z() + 1e-12) << name;
    }
  }
}

TEST(Hrp2Model, SelfCollisionPairsNameExistingDistinctLinks) {
  const RobotModel m = load_robot(manifest());
  EXPECT_GE(m.self_collision_pairs.size(), 10u);
  for (const auto& [a, b] : m.self_collision_pairs) {
    EXPECT_TRUE(m.has_link(a)) << a;
    EXPECT_TRUE(m.has_link(b)) << b;
    EXPECT_NE(a, b);
  }
}

// ---- bad input ---------------------------------------------------------------------------

const char* kTinyUrdf = R"(<?xml version="1.0"?>
<robot name="tiny">
  <link name="base"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  <link name="arm"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  <link name="finger"><inertial><mass value="0.1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <link name="tool"/>
  <joint name="j1" type="revolute"><parent link="base"/><child link="arm"/><axis xyz="0 1 0"/>LIMIT</joint>
  <joint name="j2" type="revolute"><parent link="arm"/><child link="finger"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/><mimic joint="MIMIC" multiplier="2" offset="0.1"/></joint>
  <joint name="j3" type="fixed"><parent link="finger"/><child link="tool"/></joint>
</robot>
)";

std::string tiny(const std::string& limit, const std::string& mimic = "j1") {
  std::string s = kTinyUrdf;
  s.replace(s.find("LIMIT"), 5, limit);
  s.replace(s.find("MIMIC"), 5, mimic);
  return s;
}

TEST(RobotLoader, MimicJointsAreRecordedAndNotActuated) {
  ScratchDir dir;
  const auto f =
      dir.write("tiny.urdf", tiny(R"(<limit lower="-2" upper="2" effort="5" velocity="3"/>)"));
  const RobotModel m = load_robot_urdf(f);
  ASSERT_EQ(m.actuated_joints, std::vector<std::string>{"j1"});
  const JointInfo& j2 = m.joint("j2");
  ASSERT_TRUE(j2.mimic.has_value());
  EXPECT_EQ(j2.mimic->joint, "j1");
  EXPECT_DOUBLE_EQ(j2.mimic->multiplier, 2.0);
  EXPECT_DOUBLE_EQ(j2.mimic->offset, 0.1);
  EXPECT_EQ(m.joint("j3").type, JointInfo::Type::Fixed);
  EXPECT_NEAR(m.total_mass(), 2.1, 1e-12);
  EXPECT_DOUBLE_EQ(m.joint("j1").effort, 5.0);
}

TEST(RobotLoader, RevoluteJointWithoutLimitsIsAnError) {
  ScratchDir dir;
  const auto f = dir.write("nolimit.urdf", tiny(""));
  const std::string msg = error_of([&] { load_robot_urdf(f); });
  EXPECT_THAT(msg, HasSubstr("nolimit.urdf: joint 'j1'"));
  EXPECT_THAT(msg, HasSubstr("revolute joint without <limit>"));
  const auto g =
      dir.write("badrange.urdf", tiny(R"(<limit lower="1" upper="-1" effort="5" velocity="3"/>)"));
  EXPECT_THAT(error_of([&] { load_robot_urdf(g); }),
              HasSubstr("lower (1) must be below upper (-1)"));
}

TEST(RobotLoader, MimicOfUnknownJointIsAnError) {
  ScratchDir dir;
  const auto f = dir.write(
      "mimic.urdf", tiny(R"(<limit lower="-2" upper="2" effort="5" velocity="3"/>)", "ghost"));
  const std::string msg = error_of([&] { load_robot_urdf(f); });
  EXPECT_THAT(msg, HasSubstr("mimic.urdf: joint 'j2'"));
  EXPECT_THAT(msg, HasSubstr("ghost"));
}

TEST(RobotLoader, MissingFilesAreErrors) {
  ScratchDir dir;
  EXPECT_THAT(error_of([&] { load_robot_urdf(dir.path() / "absent.urdf"); }),
              HasSubstr("absent.urdf: cannot open URDF"));
  EXPECT_THAT(error_of([&] { load_robot(dir.path() / "absent.yaml"); }),
              HasSubstr("absent.yaml: cannot open file"));
  const auto m = dir.write("robot.yaml", "name: x\nurdf: gone.urdf\n");
  EXPECT_THAT(error_of([&] { load_robot(m); }), HasSubstr("gone.urdf does not exist"));
}

TEST(RobotLoader, SurfaceOnUnknownLinkOrWithBadSizeIsAnError) {
  ScratchDir dir;
  const auto f =
      dir.write("tiny.urdf", tiny(R"(<limit lower="-2" upper="2" effort="5" velocity="3"/>)"));
  ContactSurface s{"Pad", "nowhere", Eigen::Isometry3d::Identity(), 0.1, 0.1};
  EXPECT_THAT(error_of([&] { load_robot_urdf(f, {s}); }),
              HasSubstr("surface 'Pad': link 'nowhere' is not in"));
  s.frame = "arm";
  s.half_y = 0.0;
  EXPECT_THAT(error_of([&] { load_robot_urdf(f, {s}); }), HasSubstr("half sizes must be positive"));

  // The same through a manifest: the surface file is named.
  dir.write("surfaces.yaml",
            "surfaces:\n  - {name: Pad, link: ghost_link, pose: {}, half_x: 0.1, half_y: 0.1}\n");
  const auto m = dir.write("robot.yaml", "name: tiny\nurdf: tiny.urdf\nsurfaces: surfaces.yaml\n");
  const std::string msg = error_of([&] { load_robot(m); });
  EXPECT_THAT(msg, HasSubstr("surfaces.yaml: surface 'Pad': link 'ghost_link' is not in"));
  dir.write("surfaces.yaml",
            "surfaces:\n  - {name: Pad, link: arm, pose: {}, half_x: -0.1, half_y: 0.1}\n");
  EXPECT_THAT(error_of([&] { load_robot(m); }),
              HasSubstr("surfaces.yaml: surfaces[0].half_x (line 2): expected a positive number"));
}

TEST(RobotLoader, ManifestTyposAndBadPostureAreErrors) {
  ScratchDir dir;
  dir.write("tiny.urdf", tiny(R"(<limit lower="-2" upper="2" effort="5" velocity="3"/>)"));
  auto m = dir.write("robot.yaml", "name: tiny\nurdf: tiny.urdf\nhalf_siting: {}\n");
  EXPECT_THAT(error_of([&] { load_robot(m); }),
              HasSubstr("robot.yaml: half_siting (line 3): unknown key (expected one of: name, "
                        "urdf, surfaces, half_sitting, self_collision_pairs, repair_inertia)"));
  m = dir.write("robot.yaml",
                "name: tiny\nurdf: tiny.urdf\nhalf_sitting: {base_height: 0.5, joints: {j1: 3}}\n");
  EXPECT_THAT(error_of([&] { load_robot(m); }), HasSubstr("half_sitting.joints.j1"));
  EXPECT_THAT(error_of([&] { load_robot(m); }), HasSubstr("outside the joint limits"));
  m = dir.write("robot.yaml",
                "name: tiny\nurdf: tiny.urdf\nhalf_sitting: {base_height: 0.5, joints: {j2: 0}}\n");
  EXPECT_THAT(error_of([&] { load_robot(m); }), HasSubstr("'j2' is not an actuated joint"));
  m = dir.write("robot.yaml",
                "name: tiny\nurdf: tiny.urdf\nself_collision_pairs: [[base, hand]]\n");
  EXPECT_THAT(error_of([&] { load_robot(m); }),
              HasSubstr("self_collision_pairs[0][1] (line 3): link 'hand' is not in"));
}

}  // namespace
}  // namespace mindstep::robot
