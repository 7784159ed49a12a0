// The third-party JVRC-1 URDF (nobody on this project wrote it) must load through the same path.

#include <gtest/gtest.h>
#include <tinyxml2.h>

#include <cmath>
#include <numbers>

#include "common/config.h"
#include "robot/collision_geometry.h"
#include "robot/kinematics.h"
#include "robot/robot_model.h"
#include "support/shared_data.h"

namespace mindstep::robot {
namespace {

// The sole rectangle from the rsdf (mc_rtc planar surface). mc_rtc puts the sole frame's z axis
// into the foot; our convention is the outward normal, hence the extra roll by pi.
ContactSurface sole_from_rsdf(const std::filesystem::path& rsdf, const std::string& name) {
  tinyxml2::XMLDocument doc;
  EXPECT_EQ(doc.LoadFile(rsdf.string().c_str()), tinyxml2::XML_SUCCESS);
  const tinyxml2::XMLElement* s =
      doc.FirstChildElement("robot")->FirstChildElement("planar_surface");
  ContactSurface out;
  out.name = name;
  out.frame = s->Attribute("link");
  const tinyxml2::XMLElement* origin = s->FirstChildElement("origin");
  Eigen::Vector3d xyz, rpy;
  std::sscanf(origin->Attribute("xyz"), "%lf %lf %lf", &xyz.x(), &xyz.y(), &xyz.z());
  std::sscanf(origin->Attribute("rpy"), "%lf %lf %lf", &rpy.x(), &rpy.y(), &rpy.z());
  out.pose.setIdentity();
  out.pose.translation() = xyz;
  out.pose.linear() =
      common::rotation_from_rpy(rpy) *
      Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitX()).toRotationMatrix();
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(1e9), hi = Eigen::Vector2d::Constant(-1e9);
  for (const tinyxml2::XMLElement* p = s->FirstChildElement("points")->FirstChildElement("point");
       p != nullptr; p = p->NextSiblingElement("point")) {
    Eigen::Vector2d v;
    std::sscanf(p->Attribute("xy"), "%lf %lf", &v.x(), &v.y());
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  out.half_x = 0.5 * (hi.x() - lo.x());
  out.half_y = 0.5 * (hi.y() - lo.y());
  return out;
}

TEST(Jvrc1, LoadsWithMimicFingersAndItsMass) {
  MINDSTEP_REQUIRE_SHARED(urdf, "models/jvrc1/urdf/jvrc1.urdf");
  MINDSTEP_REQUIRE_SHARED(rsdf, "models/jvrc1/rsdf/jvrc1/L_ANKLE_P_S.rsdf");
  const ContactSurface sole = sole_from_rsdf(rsdf, "LeftSole");
  EXPECT_DOUBLE_EQ(sole.half_x, 0.1);
  EXPECT_DOUBLE_EQ(sole.half_y, 0.04);
  const RobotModel m = load_robot_urdf(urdf, {sole});
  EXPECT_EQ(m.name, "jvrc1");
  int revolute = 0, mimic = 0, fixed = 0;
  for (const JointInfo& j : m.joints) {
    revolute += j.type == JointInfo::Type::Revolute;
    fixed += j.type == JointInfo::Type::Fixed;
    mimic += j.mimic.has_value();
  }
  EXPECT_EQ(revolute, 44);
  EXPECT_EQ(mimic, 10);
  EXPECT_EQ(fixed, 15);
  EXPECT_EQ(m.actuated_joints.size(), 34u);
  for (const std::string& a : m.actuated_joints) {
    EXPECT_FALSE(m.joint(a).mimic.has_value()) << a;
  }
  EXPECT_NEAR(m.total_mass(), 62.4, 1e-9);
  EXPECT_TRUE(m.half_sitting.empty());
  // Document order: the legs come first in this URDF, R_HIP_P first of all.
  EXPECT_EQ(m.actuated_joints.front(), "R_HIP_P");
  // Collision geometry is COLLADA meshes, reported as such.
  const auto shapes = collision_shapes(m);
  EXPECT_EQ(shapes.size(), 35u);
  for (const auto& s : shapes) {
    EXPECT_EQ(s.type, CollisionShape::Type::Mesh) << s.link;
  }
}

TEST(Jvrc1, SoleIsBelowThePelvisAsMeasuredInTheProvenance) {
  MINDSTEP_REQUIRE_SHARED(urdf, "models/jvrc1/urdf/jvrc1.urdf");
  MINDSTEP_REQUIRE_SHARED(rsdf, "models/jvrc1/rsdf/jvrc1/L_ANKLE_P_S.rsdf");
  const RobotModel m = load_robot_urdf(urdf, {sole_from_rsdf(rsdf, "LeftSole")});
  const KinematicTree tree(m);
  std::vector<Eigen::Isometry3d> poses(tree.num_links());
  tree.forward(Eigen::Isometry3d::Identity(), Eigen::VectorXd::Zero(34), poses);
  const ContactSurface& s = m.surface("LeftSole");
  const Eigen::Isometry3d sole = surface_in_world(s, poses[tree.link_index(s.frame)]);
  const Eigen::Vector3d pelvis = poses[tree.link_index("PELVIS_S")].translation();
  // PROVENANCE.md: pelvis origin 0.854 m above the sole at q = 0; hips at y = +-0.096.
  EXPECT_NEAR(pelvis.z() - sole.translation().z(), 0.854, 0.001);
  EXPECT_NEAR(poses[tree.link_index("L_HIP_P_S")].translation().y(), 0.096, 0.001);
  EXPECT_TRUE(sole.linear().col(2).isApprox(-Eigen::Vector3d::UnitZ(), 1e-9));
  // PROVENANCE.md: CoM 0.881 m above the sole at q = 0.
  EXPECT_NEAR(tree.center_of_mass(poses).z() - sole.translation().z(), 0.881, 0.001);
}

TEST(Jvrc1, MimicFingersFollowTheThumb) {
  MINDSTEP_REQUIRE_SHARED(urdf, "models/jvrc1/urdf/jvrc1.urdf");
  const RobotModel m = load_robot_urdf(urdf);
  const KinematicTree tree(m);
  std::vector<Eigen::Isometry3d> zero(tree.num_links()), moved(tree.num_links());
  tree.forward(Eigen::Isometry3d::Identity(), Eigen::VectorXd::Zero(34), zero);
  const double q = 0.4;
  tree.forward(Eigen::Isometry3d::Identity(), tree.joint_vector({{"R_UTHUMB", q}}), moved);
  for (const JointInfo& j : m.joints) {
    if (!j.mimic || j.mimic->joint != "R_UTHUMB") {
      continue;
    }
    // Rotation of the mimic joint = its child relative to its parent, relative to q = 0.
    const std::size_t c = tree.link_index(j.child_link), p = tree.link_index(j.parent_link);
    const Eigen::Matrix3d rel0 = (zero[p].inverse() * zero[c]).linear();
    const Eigen::Matrix3d rel = (moved[p].inverse() * moved[c]).linear();
    const Eigen::AngleAxisd turn(rel0.transpose() * rel);
    const double expected = j.mimic->multiplier * q;  // offsets cancel against q = 0
    EXPECT_NEAR(std::abs(turn.angle()), std::abs(expected), 1e-9) << j.name;
  }
}

}  // namespace
}  // namespace mindstep::robot
