#include "robot/collision_geometry.h"

#include <gtest/gtest.h>

#include "fcl_shapes.h"
#include "robot/kinematics.h"
#include "support/shared_data.h"

namespace mindstep::robot {
namespace {

RobotModel hrp2() { return load_robot(mindstep::test::source_dir() / "models/hrp2/robot.yaml"); }

TEST(CollisionGeometry, PrimitivesAreReadWithTheirAxes) {
  const RobotModel m = hrp2();
  const auto all = collision_shapes(m);
  EXPECT_EQ(all.size(), 31u);  // one primitive per link
  const auto thigh = collision_shapes(m, "LLEG_LINK2");
  ASSERT_EQ(thigh.size(), 1u);
  EXPECT_EQ(thigh[0].type, CollisionShape::Type::Cylinder);
  EXPECT_DOUBLE_EQ(thigh[0].radius, 0.055);
  EXPECT_TRUE(thigh[0].origin.linear().col(2).isApprox(Eigen::Vector3d::UnitZ(), 1e-12));
  const auto hip_roll = collision_shapes(m, "LLEG_LINK1");  // roll motor lies along x
  ASSERT_EQ(hip_roll.size(), 1u);
  EXPECT_LT((hip_roll[0].origin.linear().col(2).cwiseAbs() - Eigen::Vector3d::UnitX()).norm(),
            1e-12);
  const auto shoulder = collision_shapes(m, "LARM_LINK0");  // pitch motor lies along y
  ASSERT_EQ(shoulder.size(), 1u);
  EXPECT_LT((shoulder[0].origin.linear().col(2).cwiseAbs() - Eigen::Vector3d::UnitY()).norm(),
            1e-12);
  const auto foot = collision_shapes(m, "RLEG_LINK5");
  ASSERT_EQ(foot.size(), 1u);
  EXPECT_EQ(foot[0].type, CollisionShape::Type::Box);
  EXPECT_TRUE(foot[0].half_extents.isApprox(Eigen::Vector3d(0.115, 0.07, 0.03)));
  EXPECT_EQ(collision_shapes(m, "LARM_LINK1")[0].type, CollisionShape::Type::Sphere);
}

TEST(CollisionGeometry, DefaultSelfCollisionPairsAreApartInHalfSitting) {
  const RobotModel m = hrp2();
  const KinematicTree tree(m);
  std::vector<Eigen::Isometry3d> poses(tree.num_links());
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.translation().z() = m.half_sitting_base_height;
  tree.forward(base, m.half_sitting_vector(), poses);
  for (const auto& [a, b] : m.self_collision_pairs) {
    for (const CollisionShape& sa : collision_shapes(m, a)) {
      for (const CollisionShape& sb : collision_shapes(m, b)) {
        auto oa = test::fcl_object(sa, poses[tree.link_index(a)]);
        auto ob = test::fcl_object(sb, poses[tree.link_index(b)]);
        EXPECT_FALSE(test::intersect(oa, ob)) << a << " / " << b;
      }
    }
  }
}

TEST(CollisionGeometry, CheckerSeesAnIntersectionWhenTheLegsCross) {
  // The self-collision check above can fail: adduct both hips so the thighs overlap.
  const RobotModel m = hrp2();
  const KinematicTree tree(m);
  std::vector<Eigen::Isometry3d> poses(tree.num_links());
  Eigen::VectorXd q = m.half_sitting_vector();
  q[static_cast<Eigen::Index>(m.actuated_index("LLEG_JOINT1"))] = -0.349066;
  q[static_cast<Eigen::Index>(m.actuated_index("RLEG_JOINT1"))] = 0.349066;
  tree.forward(Eigen::Isometry3d::Identity(), q, poses);
  auto l =
      test::fcl_object(collision_shapes(m, "LLEG_LINK3")[0], poses[tree.link_index("LLEG_LINK3")]);
  auto r =
      test::fcl_object(collision_shapes(m, "RLEG_LINK3")[0], poses[tree.link_index("RLEG_LINK3")]);
  EXPECT_TRUE(test::intersect(l, r));
}

}  // namespace
}  // namespace mindstep::robot
