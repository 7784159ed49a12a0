#include "robot/kinematics.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "robot/collision_geometry.h"
#include "support/shared_data.h"
#include "test_files.h"

namespace mindstep::robot {
namespace {

using test::error_of;
using ::testing::HasSubstr;

RobotModel hrp2() { return load_robot(mindstep::test::source_dir() / "models/hrp2/robot.yaml"); }

Eigen::Isometry3d base_at(double height) {
  Eigen::Isometry3d b = Eigen::Isometry3d::Identity();
  b.translation().z() = height;
  return b;
}

// Highest world z reached by a collision primitive (exact for boxes, cylinders and spheres).
double top_of(const CollisionShape& s, const Eigen::Isometry3d& world_from_link) {
  const Eigen::Isometry3d w = world_from_link * s.origin;
  const double cz = w.translation().z();
  switch (s.type) {
    case CollisionShape::Type::Box:
      return cz + w.linear().row(2).cwiseAbs().dot(s.half_extents);
    case CollisionShape::Type::Cylinder: {
      const double az = std::abs(w.linear()(2, 2));
      return cz + az * 0.5 * s.length + s.radius * std::sqrt(std::max(0.0, 1.0 - az * az));
    }
    case CollisionShape::Type::Sphere:
      return cz + s.radius;
    case CollisionShape::Type::Mesh:
      break;
  }
  ADD_FAILURE() << "mesh in the HRP-2 model";
  return cz;
}

TEST(Kinematics, HalfSittingPutsBothSolesFlatOnTheFloor) {
  const RobotModel m = hrp2();
  const KinematicTree tree(m);
  std::vector<Eigen::Isometry3d> poses(tree.num_links());
  tree.forward(base_at(m.half_sitting_base_height), m.half_sitting_vector(), poses);
  for (const auto& [name, link, y] : {std::tuple{"LeftSole", "LLEG_LINK5", 0.095},
                                      std::tuple{"RightSole", "RLEG_LINK5", -0.095}}) {
    SCOPED_TRACE(name);
    const Eigen::Isometry3d sole = surface_in_world(m.surface(name), poses[tree.link_index(link)]);
    EXPECT_NEAR(sole.translation().z(), 0.0, 1e-6);
    EXPECT_NEAR(sole.translation().y(), y, 1e-12);
    EXPECT_LT((sole.linear().col(2) + Eigen::Vector3d::UnitZ()).norm(), 1e-9);  // level, down
    const std::string ankle =
        std::string(link).replace(std::string(link).find("LINK5"), 5, "LINK4");
    EXPECT_NEAR(poses[tree.link_index(ankle)].translation().z() - sole.translation().z(), 0.105,
                1e-12);
  }
}

TEST(Kinematics, LegMatchesThePlanarTwoLinkFormula) {
  // Independent computation: the sagittal leg is two 0.300 m links rotated by the pitch angles.
  const RobotModel m = hrp2();
  const KinematicTree tree(m);
  std::vector<Eigen::Isometry3d> poses(tree.num_links());
  Eigen::VectorXd q = m.half_sitting_vector();
  const double hp = -0.7, kn = 1.1, ap = -0.2;
  q[static_cast<Eigen::Index>(m.actuated_index("RLEG_JOINT2"))] = hp;
  q[static_cast<Eigen::Index>(m.actuated_index("RLEG_JOINT3"))] = kn;
  q[static_cast<Eigen::Index>(m.actuated_index("RLEG_JOINT4"))] = ap;
  tree.forward(base_at(0.6), q, poses);
  const Eigen::Vector3d ankle = poses[tree.link_index("RLEG_LINK4")].translation();
  const double x = -0.3 * std::sin(hp) - 0.3 * std::sin(hp + kn);
  const double z = 0.6 - 0.3 * std::cos(hp) - 0.3 * std::cos(hp + kn);
  EXPECT_NEAR(ankle.x(), x, 1e-12);
  EXPECT_NEAR(ankle.y(), -0.095, 1e-12);
  EXPECT_NEAR(ankle.z(), z, 1e-12);
  // Foot pitch = sum of the three pitch angles.
  const Eigen::Matrix3d foot = poses[tree.link_index("RLEG_LINK5")].linear();
  EXPECT_TRUE(foot.isApprox(
      Eigen::AngleAxisd(hp + kn + ap, Eigen::Vector3d::UnitY()).toRotationMatrix(), 1e-12));
}

TEST(Kinematics, StandingStraightIs154MetresTall) {
  const RobotModel m = hrp2();
  const KinematicTree tree(m);
  std::vector<Eigen::Isometry3d> poses(tree.num_links());
  // Straight legs: hip pitch axis = 0.300 + 0.300 + 0.105 m above the soles.
  tree.forward(base_at(0.705), Eigen::VectorXd::Zero(30), poses);
  const Eigen::Isometry3d sole =
      surface_in_world(m.surface("LeftSole"), poses[tree.link_index("LLEG_LINK5")]);
  EXPECT_NEAR(sole.translation().z(), 0.0, 1e-12);
  double top = -1.0;
  std::string top_link;
  for (const CollisionShape& s : collision_shapes(m)) {
    const double t = top_of(s, poses[tree.link_index(s.link)]);
    if (t > top) {
      top = t;
      top_link = s.link;
    }
  }
  EXPECT_NEAR(top, 1.54, 1e-9);
  EXPECT_EQ(top_link, "HEAD_LINK1");
}

TEST(Kinematics, HalfSittingCentreOfMassIsOverTheSupport) {
  const RobotModel m = hrp2();
  const KinematicTree tree(m);
  EXPECT_NEAR(tree.total_mass(), 58.0, 1e-9);
  std::vector<Eigen::Isometry3d> poses(tree.num_links());
  tree.forward(base_at(m.half_sitting_base_height), m.half_sitting_vector(), poses);
  const Eigen::Vector3d com = tree.center_of_mass(poses);
  std::cout << "half-sitting CoM (world, m): " << com.transpose() << "\n";
  ::testing::Test::RecordProperty("com_x", std::to_string(com.x()));
  ::testing::Test::RecordProperty("com_z", std::to_string(com.z()));
  const Eigen::Isometry3d left =
      surface_in_world(m.surface("LeftSole"), poses[tree.link_index("LLEG_LINK5")]);
  const Eigen::Isometry3d right =
      surface_in_world(m.surface("RightSole"), poses[tree.link_index("RLEG_LINK5")]);
  // Between the feet and inside the fore-aft extent of the soles.
  EXPECT_LT(com.y(), left.translation().y());
  EXPECT_GT(com.y(), right.translation().y());
  EXPECT_NEAR(com.y(), 0.0, 1e-12);  // left/right symmetric model
  EXPECT_LT(std::abs(com.x() - left.translation().x()), 0.5 * m.surface("LeftSole").half_x);
  // HRP-2's walking pattern generator uses a CoM height of 0.814 m.
  EXPECT_NEAR(com.z(), 0.814, 0.01);

  // Cross-check the CoM against a direct sum over the URDF inertials and link_poses().
  const auto by_name = link_poses(m, base_at(m.half_sitting_base_height), m.half_sitting);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  std::vector<urdf::LinkSharedPtr> links;
  m.urdf->getLinks(links);
  for (const auto& l : links) {
    const auto& p = l->inertial->origin.position;
    sum += l->inertial->mass * (by_name.at(l->name) * Eigen::Vector3d(p.x, p.y, p.z));
  }
  EXPECT_TRUE((sum / m.total_mass()).isApprox(com, 1e-12));
}

TEST(Kinematics, BaseMotionMovesEveryLinkRigidly) {
  const RobotModel m = hrp2();
  const KinematicTree tree(m);
  std::vector<Eigen::Isometry3d> a(tree.num_links()), b(tree.num_links());
  const Eigen::VectorXd q = m.half_sitting_vector();
  tree.forward(Eigen::Isometry3d::Identity(), q, a);
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.translate(Eigen::Vector3d(0.3, -1.2, 0.7));
  base.rotate(Eigen::AngleAxisd(0.8, Eigen::Vector3d(1, 2, 3).normalized()));
  tree.forward(base, q, b);
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_TRUE((base * a[i]).isApprox(b[i], 1e-12)) << tree.link_names()[i];
  }
}

TEST(Kinematics, LinksAreInTopologicalOrder) {
  const RobotModel m = hrp2();
  const KinematicTree tree(m);
  ASSERT_EQ(tree.num_links(), 31u);
  EXPECT_EQ(tree.link_names()[0], "WAIST");
  for (const JointInfo& j : m.joints) {
    EXPECT_LT(tree.link_index(j.parent_link), tree.link_index(j.child_link)) << j.name;
  }
}

TEST(Kinematics, MimicJointsFollowTheirSource) {
  test::ScratchDir dir;
  const auto f = dir.write("mimic.urdf", R"(<?xml version="1.0"?>
<robot name="m">
  <link name="base"/>
  <link name="a"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
  <link name="b"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
  <link name="c"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
  <joint name="ja" type="revolute"><parent link="base"/><child link="a"/><origin xyz="0 0 1"/><axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
  <joint name="jb" type="revolute"><parent link="a"/><child link="b"/><origin xyz="1 0 0"/><axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="1" velocity="1"/><mimic joint="ja" multiplier="-0.5" offset="0.2"/></joint>
  <joint name="jc" type="prismatic"><parent link="b"/><child link="c"/><origin xyz="1 0 0"/><axis xyz="1 0 0"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
</robot>
)");
  const RobotModel m = load_robot_urdf(f);
  ASSERT_EQ(m.actuated_joints, (std::vector<std::string>{"ja", "jc"}));
  const KinematicTree tree(m);
  std::vector<Eigen::Isometry3d> poses(tree.num_links());
  const double qa = 0.9, qc = 0.25;
  tree.forward(Eigen::Isometry3d::Identity(), tree.joint_vector({{"ja", qa}, {"jc", qc}}), poses);
  const double qb = -0.5 * qa + 0.2;
  const Eigen::Vector3d b_expected(std::cos(qa), std::sin(qa), 1.0);
  EXPECT_TRUE(poses[tree.link_index("b")].translation().isApprox(b_expected, 1e-12));
  const Eigen::Vector3d c_expected =
      b_expected + (1.0 + qc) * Eigen::Vector3d(std::cos(qa + qb), std::sin(qa + qb), 0.0);
  EXPECT_TRUE(poses[tree.link_index("c")].translation().isApprox(c_expected, 1e-12));
}

TEST(Kinematics, SizeMismatchesAndUnknownJointsAreReported) {
  const RobotModel m = hrp2();
  const KinematicTree tree(m);
  std::vector<Eigen::Isometry3d> poses(tree.num_links());
  EXPECT_THAT(error_of([&] {
                tree.forward(Eigen::Isometry3d::Identity(), Eigen::VectorXd::Zero(29), poses);
              }),
              HasSubstr("q has 29 entries, the model has 30 actuated joints"));
  std::vector<Eigen::Isometry3d> small(3);
  EXPECT_THAT(error_of([&] {
                tree.forward(Eigen::Isometry3d::Identity(), Eigen::VectorXd::Zero(30), small);
              }),
              HasSubstr("output has 3 poses, the model has 31 links"));
  EXPECT_THAT(error_of([&] {
                tree.joint_vector({{"LLEG_JOINT9", 0.0}});
              }),
              HasSubstr("'LLEG_JOINT9' is not an actuated joint"));
  EXPECT_THAT(error_of([&] { tree.link_index("FOOT"); }), HasSubstr("no link named 'FOOT'"));
}

}  // namespace
}  // namespace mindstep::robot
