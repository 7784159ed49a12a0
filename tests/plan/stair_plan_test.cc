// The committed plans models/plans/stair.yaml, stair_close.yaml and stair_kerb.yaml (Figure 5
// sequence): valid for their scene, and every posture statically plausible by forward kinematics
// alone: the soles in contact sit on their planned placements, the stored CoM is the posture's CoM,
// and the CoM lies over the support polygon of the state's contacts (and, for an adding state, over
// the support of the previous state, which carries the robot while the link moves).

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "plan/contact_plan.h"
#include "robot/collision_geometry.h"
#include "robot/fcl_geometry.h"
#include "robot/kinematics.h"
#include "support/shared_data.h"

namespace mindstep::plans {
namespace {

using Polygon = std::vector<Eigen::Vector2d>;

double cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
}

// Andrew's monotone chain, counter-clockwise.
Polygon convex_hull(Polygon p) {
  std::sort(p.begin(), p.end(), [](const auto& a, const auto& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  Polygon h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(h[k - 2], h[k - 1], p[i - 1]) <= 0) --k;
    h[k++] = p[i - 1];
  }
  h.resize(k - 1);
  return h;
}

// Signed distance of `q` inside the convex CCW polygon (> 0 inside).
double inside_margin(const Polygon& h, const Eigen::Vector2d& q) {
  double m = 1e9;
  for (std::size_t i = 0; i < h.size(); ++i) {
    const Eigen::Vector2d& a = h[i];
    const Eigen::Vector2d& b = h[(i + 1) % h.size()];
    m = std::min(m, cross(a, b, q) / (b - a).norm());
  }
  return m;
}

Polygon support(const robot::RobotModel& robot, const robot::Scene& scene, const PlanState& s) {
  Polygon pts;
  for (const ContactPlacement& c : s.contacts) {
    const robot::ContactSurface& rs = robot.surface(c.robot_surface);
    const Eigen::Isometry3d pose = placement_pose(scene, c);
    for (const double sx : {-1.0, 1.0}) {
      for (const double sy : {-1.0, 1.0}) {
        pts.push_back((pose * Eigen::Vector3d(sx * rs.half_x, sy * rs.half_y, 0)).head<2>());
      }
    }
  }
  return convex_hull(pts);
}

bool collide(fcl::CollisionObjectd& a, fcl::CollisionObjectd& b) {
  fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  fcl::collide(&a, &b, request, result);
  return result.isCollision();
}

class StairPlan : public ::testing::TestWithParam<std::string> {};

TEST_P(StairPlan, PosturesAreStaticallyPlausible) {
  const std::filesystem::path root = mindstep::test::source_dir();
  const robot::RobotModel robot = robot::load_robot(root / "models/hrp2/robot.yaml");
  const robot::Scene scene =
      robot::load_scene(root / "models/scenes" / (GetParam() + ".yaml"), robot);
  const ContactPlan plan = load_contact_plan(root / "models/plans" / (GetParam() + ".yaml"));
  ASSERT_NO_THROW(validate_contact_plan(plan, robot, scene, GetParam() + ".yaml"));
  ASSERT_EQ(plan.states.size(), 5u);

  const robot::KinematicTree tree(robot);
  std::vector<Eigen::Isometry3d> poses(tree.num_links());
  const std::vector<robot::CollisionShape> shapes = robot::collision_shapes(robot);
  constexpr double kSupportMargin = 0.02;  // m: CoM at least this far inside the support polygon
  for (std::size_t k = 0; k < plan.states.size(); ++k) {
    SCOPED_TRACE("state " + std::to_string(k));
    const PlanState& s = plan.states[k];
    tree.forward(s.base_pose(), s.joint_position, poses);
    for (const ContactPlacement& c : s.contacts) {
      const robot::ContactSurface& rs = robot.surface(c.robot_surface);
      const Eigen::Isometry3d actual = poses[tree.link_index(rs.frame)] * rs.pose;
      const Eigen::Isometry3d planned = placement_pose(scene, c);
      EXPECT_LT((actual.translation() - planned.translation()).norm(), 1e-3) << c.robot_surface;
      EXPECT_GT(actual.linear().col(2).dot(planned.linear().col(2)), std::cos(1e-3))
          << c.robot_surface << " not flat on " << c.scene_surface;
      EXPECT_GT(actual.linear().col(0).dot(planned.linear().col(0)), std::cos(1e-3))
          << c.robot_surface << " yaw";
    }
    const Eigen::Vector3d com = tree.center_of_mass(poses);
    EXPECT_LT((com - s.com).norm(), 1e-6) << "stored CoM is not the posture's";
    EXPECT_GT(inside_margin(support(robot, scene, s), com.head<2>()), kSupportMargin);
    if (s.transition == TransitionType::AddContact) {
      EXPECT_GT(inside_margin(support(robot, scene, plan.states[k - 1]), com.head<2>()),
                kSupportMargin)
          << "CoM target of the move is not over the support that carries it";
    }
    // No collision primitive sinks into a scene body (the bodies shrunk by 2 mm, so that soles
    // resting on a surface do not count), and the manifest's self-collision pairs stay apart.
    std::vector<fcl::CollisionObjectd> bodies;
    for (const robot::SceneBody& b : scene.bodies) {
      const Eigen::Vector3d shrunk = 2.0 * b.half_extents - Eigen::Vector3d::Constant(0.004);
      bodies.emplace_back(std::make_shared<fcl::Boxd>(shrunk), b.pose);
    }
    std::vector<fcl::CollisionObjectd> parts;
    std::vector<std::string> part_link;
    for (const robot::CollisionShape& shape : shapes) {
      auto g = robot::fcl_geometry(shape);
      if (!g) continue;
      parts.emplace_back(g, poses[tree.link_index(shape.link)] * shape.origin);
      part_link.push_back(shape.link);
    }
    for (std::size_t i = 0; i < parts.size(); ++i) {
      for (std::size_t b = 0; b < bodies.size(); ++b) {
        EXPECT_FALSE(collide(parts[i], bodies[b]))
            << part_link[i] << " in " << scene.bodies[b].name;
      }
      for (std::size_t j = 0; j < parts.size(); ++j) {
        for (const auto& [la, lb] : robot.self_collision_pairs) {
          if (part_link[i] == la && part_link[j] == lb) {
            EXPECT_FALSE(collide(parts[i], parts[j])) << la << " touches " << lb;
          }
        }
      }
    }
  }
  // Ends with both soles on the step top.
  for (const ContactPlacement& c : plan.states.back().contacts) {
    EXPECT_EQ(c.scene_surface, "step_top");
  }
}

TEST(SupportPolygon, HullAndMarginAgreeWithAHandComputedSquare) {
  const Polygon h = convex_hull({{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0.5, 0.5}, {0.2, 0.9}});
  EXPECT_EQ(h.size(), 4u);
  EXPECT_NEAR(inside_margin(h, {0.5, 0.5}), 0.5, 1e-12);
  EXPECT_NEAR(inside_margin(h, {0.9, 0.5}), 0.1, 1e-12);
  EXPECT_LT(inside_margin(h, {1.2, 0.5}), 0.0);
}

INSTANTIATE_TEST_SUITE_P(Plans, StairPlan, ::testing::Values("stair", "stair_close", "stair_kerb"));

}  // namespace
}  // namespace mindstep::plans
