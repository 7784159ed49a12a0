// The search's goal test and heuristic on the stair scene, against values worked out by hand
// from the scene file: the step top's centre is at (0.65, 0, 0.15) m, the initial soles at
// x = 0.0195 m on the floor, the goal soles at y = +-0.095 m on the step top.
#include "planner/contact_heuristic.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "support/shared_data.h"

namespace mindstep::planner {
namespace {

class ContactHeuristicTest : public ::testing::Test {
 protected:
  robot::RobotModel model =
      robot::load_robot(mindstep::test::source_dir() / "models/hrp2/robot.yaml");
  robot::Scene scene =
      robot::load_scene(mindstep::test::source_dir() / "models/scenes/stair.yaml", model);
  ContactState goal{
      {{"LeftSole", "step_top", {0.0, 0.095}, 0.0}, {"RightSole", "step_top", {0.0, -0.095}, 0.0}}};
  ContactHeuristic heuristic{scene, goal, 0.15, 0.2, 0.4};
  ContactState initial{{{"LeftSole", "floor_top", {0.0195, 0.095}, 0.0},
                        {"RightSole", "floor_top", {0.0195, -0.095}, 0.0}}};
  /// Floor sole to its goal on the step: 0.6305 m forward, 0.15 m up.
  double d = std::hypot(0.65 - 0.0195, 0.15);
};

TEST_F(ContactHeuristicTest, PlacementGeometry) {
  EXPECT_NEAR((contact_point(scene, goal.contacts[0]) - Eigen::Vector3d(0.65, 0.095, 0.15)).norm(),
              0.0, 1e-12);
  EXPECT_NEAR(goal_distance(scene, contact_point(scene, initial.contacts[0]), goal.contacts[0]), d,
              1e-12);
  // A goal anywhere on the step top: the distance to its rectangle (0.25 m half depth).
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const Contact anywhere{"LeftSole", "step_top", {nan, nan}, nan};
  EXPECT_FALSE(has_position(anywhere));
  EXPECT_NEAR(goal_distance(scene, Eigen::Vector3d(0.65 + 0.25 + 0.3, 0.2, 0.15), anywhere), 0.3,
              1e-12);
  EXPECT_NEAR(goal_distance(scene, Eigen::Vector3d(0.7, 0.2, 0.25), anywhere), 0.1, 1e-12);
  Eigen::Isometry3d turned = Eigen::Isometry3d::Identity();
  turned.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  EXPECT_NEAR(heading_of(turned), 0.7, 1e-12);
}

TEST_F(ContactHeuristicTest, GoalToleranceAndYaw) {
  EXPECT_TRUE(heuristic.is_goal(goal));
  EXPECT_EQ(heuristic.estimate(goal, {}), 0.0);
  ContactState off = goal;
  off.contacts[0].position.x() += 0.14;  // inside the 0.15 m tolerance
  EXPECT_TRUE(heuristic.is_goal(off));
  off.contacts[0].position.x() += 0.02;  // 0.16 m off
  EXPECT_FALSE(heuristic.is_goal(off));
  EXPECT_EQ(heuristic.missing(off), "LeftSole on step_top");
  ContactState turned = goal;
  turned.contacts[1].yaw = 0.25;  // beyond the 0.2 rad tolerance
  EXPECT_FALSE(heuristic.matches(turned.contacts[1], goal.contacts[1]));
  turned.contacts[1].yaw = 2.0 * M_PI + 0.1;  // the same as 0.1 rad
  EXPECT_TRUE(heuristic.matches(turned.contacts[1], goal.contacts[1]));
  // A third contact is not the goal, and costs a remove.
  const ContactState extra = goal.with({"LeftPalm", "floor_top", {0.3, 0.3}, 0.0});
  EXPECT_FALSE(heuristic.is_goal(extra));
  EXPECT_DOUBLE_EQ(heuristic.estimate(extra, {}), 1.0);
  EXPECT_EQ(heuristic.missing(initial), "LeftSole on step_top, RightSole on step_top");
}

TEST_F(ContactHeuristicTest, EstimatesCountRemovesAndAdds) {
  // Each misplaced sole: a remove and an add per step length beyond the tolerance, at least 2.
  const double misplaced = 2.0 * std::max(1.0, (d - 0.15) / 0.4);
  EXPECT_NEAR(heuristic.estimate(initial, {}), 2.0 * misplaced, 1e-12);
  // The right sole lifted (it last touched the floor): an add after its further steps.
  const ContactState lifted = initial.without("RightSole");
  const std::map<std::string, Eigen::Vector3d> last{
      {"RightSole", contact_point(scene, initial.contacts[1])}};
  const double free = 1.0 + 2.0 * std::max(0.0, (d - 0.15) / 0.4 - 1.0);
  EXPECT_NEAR(heuristic.estimate(lifted, last), misplaced + free, 1e-12);
  // Without a last touch the free sole counts one add.
  EXPECT_NEAR(heuristic.estimate(lifted, {}), misplaced + 1.0, 1e-12);
  // The right sole on the goal: only the left is left.
  const ContactState half = initial.without("RightSole").with(goal.contacts[1]);
  EXPECT_NEAR(heuristic.estimate(half, {}), misplaced, 1e-12);
}

}  // namespace
}  // namespace mindstep::planner
