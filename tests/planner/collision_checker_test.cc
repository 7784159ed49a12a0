// Collision distances against geometry computed by hand: a raised robot over the floor (the
// lowest point of a box foot is exact), penetration when lowered, and the self pairs.
#include "planner/collision_checker.h"

#include <gtest/gtest.h>

#include "support/shared_data.h"

namespace mindstep::planner {
namespace {

class CollisionCheckerTest : public ::testing::Test {
 protected:
  robot::RobotModel model =
      robot::load_robot(mindstep::test::source_dir() / "models/hrp2/robot.yaml");
  robot::Scene scene =
      robot::load_scene(mindstep::test::source_dir() / "models/scenes/flat_ground.yaml", model);
  robot::KinematicTree tree{model};

  std::size_t pair(const std::string& link, const std::string& other, const CollisionChecker& c) {
    for (std::size_t i = 0; i < c.pairs().size(); ++i) {
      if (c.pairs()[i].link == link && c.pairs()[i].other_name == other) {
        return i;
      }
    }
    ADD_FAILURE() << "no pair " << link << " / " << other;
    return 0;
  }
  /// Lowest z of a box shape of `link` (its bottom face is parallel to the floor here).
  double box_bottom(const std::string& link, const std::vector<Eigen::Isometry3d>& poses) {
    for (const robot::CollisionShape& s : robot::collision_shapes(model, link)) {
      const Eigen::Isometry3d w = poses[tree.link_index(link)] * s.origin;
      return w.translation().z() - w.linear().row(2).cwiseAbs().dot(s.half_extents);
    }
    return 0.0;
  }
};

TEST_F(CollisionCheckerTest, FootToFloorDistanceFollowsTheBaseHeight) {
  const CollisionChecker checker(model, scene, tree);
  std::vector<Eigen::Isometry3d> poses(tree.num_links());
  const std::size_t foot = pair("LLEG_LINK5", "floor", checker);
  for (double lift : {0.1, 0.03, -0.01}) {
    Eigen::Isometry3d base = scene.base_pose;
    base.translation().z() += lift;
    tree.forward(base, model.half_sitting_vector(), poses);
    const double expected = box_bottom("LLEG_LINK5", poses);
    EXPECT_NEAR(checker.distance(foot, poses), expected, 1e-6) << "lift " << lift;
    // A cutoff below the true distance never changes a returned value below the cutoff.
    const double bounded = checker.distance(foot, poses, 0.02);
    if (expected < 0.02) {
      EXPECT_NEAR(bounded, expected, 1e-6);
    } else {
      EXPECT_GE(bounded, 0.02);
      EXPECT_LE(bounded, expected + 1e-9);
    }
  }
}

TEST_F(CollisionCheckerTest, HalfSittingIsFreeOfSelfCollision) {
  const CollisionChecker checker(model, scene, tree);
  std::vector<Eigen::Isometry3d> poses(tree.num_links());
  tree.forward(scene.base_pose, model.half_sitting_vector(), poses);
  std::size_t self = 0;
  for (std::size_t i = 0; i < checker.pairs().size(); ++i) {
    if (checker.pairs()[i].self) {
      ++self;
      EXPECT_GT(checker.distance(i, poses), 0.0)
          << checker.pairs()[i].link << " / " << checker.pairs()[i].other_name;
    }
  }
  EXPECT_GE(self, model.self_collision_pairs.size());
  // Feet apart by 0.19 m between centres, boxes 0.14 m wide: 0.05 m between the inner faces.
  EXPECT_NEAR(checker.distance(pair("LLEG_LINK5", "RLEG_LINK5", checker), poses), 0.05, 1e-3);
}

}  // namespace
}  // namespace mindstep::planner
