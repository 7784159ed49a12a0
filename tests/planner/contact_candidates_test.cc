// The search's candidate generator on the stair and handrail scenes: every placement lies on
// its scene surface inside the edge margin, never under the step, with the soles' yaw of the
// goal and the palms' default yaw; the goal and the short-stride candidate are there at the
// positions worked out by hand; the same seed gives the same placements; a full state gets
// none; the start of a hand add turns only the wrist, toward the rail.
#include "planner/contact_candidates.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

#include "planner/contact_heuristic.h"
#include "support/shared_data.h"

namespace mindstep::planner {
namespace {

class ContactCandidatesTest : public ::testing::Test {
 protected:
  robot::Scene load(const std::string& name) {
    return robot::load_scene(mindstep::test::source_dir() / ("models/scenes/" + name + ".yaml"),
                             model);
  }
  robot::RobotModel model =
      robot::load_robot(mindstep::test::source_dir() / "models/hrp2/robot.yaml");
  robot::KinematicTree tree{model};
  ContactPlannerConfig config;
};

bool same(const Contact& a, const Contact& b) {
  return a.robot_surface == b.robot_surface && a.scene_surface == b.scene_surface &&
         a.position == b.position && a.yaw == b.yaw;
}

TEST_F(ContactCandidatesTest, PlacementsOnTheStair) {
  const robot::Scene scene = load("stair");
  const ContactCandidates candidates(model, scene, tree, config);
  // The left sole holds the robot; the right one last touched the floor at x = 0.0195 m and its
  // goal is 0.23 m ahead on the floor.
  const ContactState stance{{{"LeftSole", "floor_top", {0.0195, 0.095}, 0.0}}};
  const ContactState goal{{{"LeftSole", "floor_top", {0.0195, 0.095}, 0.0},
                           {"RightSole", "floor_top", {0.25, -0.095}, 0.0}}};
  const std::map<std::string, Eigen::Vector3d> last{
      {"RightSole", contact_point(scene, {"RightSole", "floor_top", {0.0195, -0.095}, 0.0})}};
  std::mt19937_64 rng(7);
  const std::vector<Contact> placements = candidates.placements(stance, 0.0, goal, last, rng);
  ASSERT_FALSE(placements.empty());
  int right_on_floor = 0;
  bool goal_found = false, stride_found = false;
  for (const Contact& c : placements) {
    EXPECT_NE(c.robot_surface, "LeftSole") << "a surface in contact was placed again";
    const robot::ContactSurface& rs = model.surface(c.robot_surface);
    const robot::ContactSurface& ss = scene.surface(c.scene_surface);
    const Eigen::Isometry3d sf = scene.surface_in_world(c.scene_surface);
    const Eigen::Rotation2Dd turn(c.yaw);
    for (const Eigen::Vector2d& corner :
         {Eigen::Vector2d(rs.half_x, rs.half_y), Eigen::Vector2d(-rs.half_x, rs.half_y),
          Eigen::Vector2d(rs.half_x, -rs.half_y), Eigen::Vector2d(-rs.half_x, -rs.half_y)}) {
      const Eigen::Vector2d local = c.position + turn * corner;
      // Inside the surface by the edge margin (both surfaces leave room for it).
      EXPECT_LE(std::abs(local.x()), ss.half_x - config.edge_margin + 1e-9) << c.scene_surface;
      EXPECT_LE(std::abs(local.y()), ss.half_y - config.edge_margin + 1e-9) << c.scene_surface;
      // Not under the step (x 0.40-0.90 m, |y| < 0.5 m).
      const Eigen::Vector3d w = sf * Eigen::Vector3d(local.x(), local.y(), 0.0);
      if (c.scene_surface == "floor_top") {
        EXPECT_FALSE(w.x() > 0.4 && w.x() < 0.9 && std::abs(w.y()) < 0.5)
            << c.robot_surface << " under the step at " << w.transpose();
      }
    }
    if (c.robot_surface == "RightSole") {
      EXPECT_NEAR(c.yaw, 0.0, 1e-12);  // the goal's yaw, carried to every surface
      right_on_floor += c.scene_surface == "floor_top";
    } else {
      EXPECT_NEAR(std::abs(c.yaw), M_PI, 1e-12) << c.robot_surface;  // default_yaw
    }
    goal_found |= same(c, goal.contacts[1]);
    // The short stride: the point of the goal tolerance nearest the last touch.
    stride_found |=
        c.robot_surface == "RightSole" && c.scene_surface == "floor_top" &&
        (c.position - Eigen::Vector2d(0.25 - 0.999 * config.goal_tolerance, -0.095)).norm() < 1e-12;
  }
  EXPECT_TRUE(goal_found);
  EXPECT_TRUE(stride_found);
  // Goal, short stride, grid point, then at most samples_per_surface random ones.
  EXPECT_GE(right_on_floor, 3);
  EXPECT_LE(right_on_floor, 3 + config.samples_per_surface);

  std::mt19937_64 again(7), other(8);
  const std::vector<Contact> repeated = candidates.placements(stance, 0.0, goal, last, again);
  ASSERT_EQ(repeated.size(), placements.size());
  for (std::size_t i = 0; i < placements.size(); ++i) EXPECT_TRUE(same(repeated[i], placements[i]));
  const std::vector<Contact> reseeded = candidates.placements(stance, 0.0, goal, last, other);
  bool differs = reseeded.size() != placements.size();
  for (std::size_t i = 0; !differs && i < placements.size(); ++i) {
    differs = !same(reseeded[i], placements[i]);
  }
  EXPECT_TRUE(differs) << "the random placements do not depend on the sampler";

  ContactPlannerConfig one = config;
  one.max_contacts = 1;
  const ContactCandidates full(model, scene, tree, one);
  EXPECT_TRUE(full.placements(stance, 0.0, goal, last, rng).empty());
}

TEST_F(ContactCandidatesTest, LimbsAndTheStartOfAHandAdd) {
  const robot::Scene scene = load("handrail_step");
  const ContactCandidates candidates(model, scene, tree, config);
  const Limb& leg = candidates.limb("RightSole");
  EXPECT_FALSE(leg.can_crouch);
  EXPECT_GT(leg.length, 0.4);
  EXPECT_LT(leg.length, 1.0);
  const Limb& arm = candidates.limb("LeftPalm");
  EXPECT_TRUE(arm.can_crouch);
  ASSERT_GE(arm.last_joint, 0);
  EXPECT_LT(arm.last_lower, arm.last_upper);

  Posture parent;
  parent.base = scene.base_pose;
  parent.joints = tree.joint_vector(scene.posture);
  const Contact rail{"LeftPalm", "rail_top", {-0.3, 0.0}, M_PI};
  const Posture start = candidates.facing_start(parent, rail);
  const Eigen::Vector3d normal = scene.surface_in_world("rail_top").linear().col(2);
  auto facing = [&](const Posture& p) {
    std::vector<Eigen::Isometry3d> poses(tree.num_links());
    tree.forward(p.base, p.joints, poses);
    const robot::ContactSurface& palm = model.surface("LeftPalm");
    return (poses[tree.link_index(palm.frame)] * palm.pose).linear().col(2).dot(normal);
  };
  EXPECT_LT(facing(start), facing(parent) - 1e-3) << "the palm was not turned to the rail";
  for (Eigen::Index j = 0; j < parent.joints.size(); ++j) {
    if (j != arm.last_joint) {
      EXPECT_EQ(start.joints[j], parent.joints[j]) << "joint " << j;
    }
  }
  EXPECT_GE(start.joints[arm.last_joint], arm.last_lower);
  EXPECT_LE(start.joints[arm.last_joint], arm.last_upper);
  // A sole has no such joint: its start is the parent's posture.
  const Posture foot =
      candidates.facing_start(parent, {"RightSole", "floor_top", {0.2, -0.095}, 0.0});
  EXPECT_EQ(foot.joints, parent.joints);
}

TEST_F(ContactCandidatesTest, UnknownRobotSurfaceIsNamed) {
  const robot::Scene scene = load("stair");
  config.robot_surfaces.push_back("LeftKnee");
  try {
    const ContactCandidates candidates(model, scene, tree, config);
    ADD_FAILURE() << "an unknown robot surface was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'LeftKnee'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace mindstep::planner
