// SceneCollisionDampers::assemble runs at 1 kHz. This binary wraps the C allocation functions with
// counters. FCL's distance queries and Simbody's Jacobian queries allocate internally, which the
// class cannot change, so the contract checked is: with every pair beyond the bounding early-out a
// tick allocates nothing (poses, bounds, exclusions), and with one close pair it allocates exactly
// what the same FCL and model queries allocate when made directly.

#include <fcl/narrowphase/distance.h>
#include <gtest/gtest.h>

#include <cstdio>

#include "controller/scene_collision_dampers.h"
#include "robot/collision_geometry.h"
#include "robot/fcl_geometry.h"
#include "support/allocation_counter.h"
#include "support/shared_data.h"

namespace mindstep::controller {
namespace {

struct World {
  robot::RobotModel model =
      robot::load_robot(mindstep::test::source_dir() / "models/hrp2/robot.yaml");
  robot::Scene stair =
      robot::load_scene(mindstep::test::source_dir() / "models/scenes/stair.yaml", model);
  dynamics::SimbodyRobot robot{model};
  robot::CollisionShape foot;
  Eigen::Isometry3d foot_pose;  // the sole box in the world

  World() {
    dynamics::FloatingBaseState s =
        dynamics::FloatingBaseState::zero(static_cast<Eigen::Index>(model.actuated_joints.size()));
    s.base_position = stair.base_pose.translation();
    s.base_orientation = Eigen::Quaterniond(stair.base_pose.linear());
    s.joint_positions = model.half_sitting_vector();
    s.joint_velocities.setConstant(0.05);
    robot.set_state(s);
    for (const robot::CollisionShape& c : robot::collision_shapes(model, "LLEG_LINK5")) {
      if (c.type == robot::CollisionShape::Type::Box) foot = c;
    }
    foot_pose = robot.link_pose(robot.link_index("LLEG_LINK5")) * foot.origin;
  }
  robot::Scene one_box(const Eigen::Vector3d& offset_in_foot) const {
    robot::Scene scene;
    robot::SceneBody body;
    body.name = "box";
    body.half_extents = Eigen::Vector3d(0.25, 0.5, 0.075);
    body.pose = foot_pose;
    body.pose.translation() = foot_pose * offset_in_foot;
    scene.bodies.push_back(body);
    return scene;
  }
};

long assemble_allocations(SceneCollisionDampers& dampers, const dynamics::SimbodyRobot& robot,
                          int ticks, int& rows) {
  Eigen::VectorXd nu = Eigen::VectorXd::Constant(robot.num_velocities(), 0.05);
  Eigen::MatrixXd C(dampers.num_shape_pairs(), robot.num_velocities());
  Eigen::VectorXd lower(dampers.num_shape_pairs());
  auto ex = dampers.make_exclusions();
  rows = dampers.assemble(robot, nu, 1e-3, ex, C, lower);  // warm-up (FCL's static tables)
  test::AllocationCounter counter;
  for (int k = 0; k < ticks; ++k) {
    ex.clear();
    dampers.exclude_contact(ex, 0, 0);
    rows = dampers.assemble(robot, nu, 1e-3, ex, C, lower);
  }
  return counter.count();
}

TEST(SceneCollisionDampersAllocation, FarPairsAllocateNothing) {
  World w;
  SceneCollisionConfig config;  // every link
  robot::Scene scene = w.one_box(Eigen::Vector3d(2.0, 0.0, 0.0));
  robot::ContactSurface top;
  top.name = "top";
  top.frame = "box";
  top.half_x = top.half_y = 0.1;
  scene.surfaces.push_back(top);
  SceneCollisionDampers dampers(w.model, w.robot, scene, config);
  int rows = -1;
  EXPECT_EQ(assemble_allocations(dampers, w.robot, 100, rows), 0);
  EXPECT_EQ(rows, 0);
}

TEST(SceneCollisionDampersAllocation, ACloseTickAllocatesOnlyInsideTheQueries) {
  World w;
  SceneCollisionConfig config;
  robot::Scene scene = w.one_box(Eigen::Vector3d(0.0, 0.0, -(w.foot.half_extents.z() + 0.095)));
  robot::ContactSurface top;
  top.name = "top";
  top.frame = "box";
  top.half_x = top.half_y = 0.1;
  scene.surfaces.push_back(top);
  // LeftSole is robot surface 0 (models/hrp2/surfaces.yaml); assemble_allocations excludes
  // (surface 0, scene surface 0) every tick, so use the right foot here.
  ASSERT_EQ(w.model.surfaces[0].frame, "LLEG_LINK5");
  config.links = {"RLEG_LINK5"};
  SceneCollisionDampers dampers(w.model, w.robot, scene, config);
  int rows = -1;
  const int ticks = 50;
  const long allocations = assemble_allocations(dampers, w.robot, ticks, rows);
  ASSERT_EQ(rows, 1);

  // The same queries, made directly.
  const int link = w.robot.link_index("RLEG_LINK5");
  robot::CollisionShape right;
  for (const robot::CollisionShape& c : robot::collision_shapes(w.model, "RLEG_LINK5")) {
    if (c.type == robot::CollisionShape::Type::Box) right = c;
  }
  const auto shape = robot::fcl_geometry(right);
  const auto box = robot::fcl_geometry(scene.bodies[0]);
  const fcl::Transform3d ts((w.robot.link_pose(link) * right.origin).matrix());
  const fcl::Transform3d tb(scene.bodies[0].pose.matrix());
  Eigen::MatrixXd J(6, w.robot.num_velocities());
  fcl::DistanceRequestd request;
  request.enable_nearest_points = true;
  request.enable_signed_distance = true;
  request.gjk_solver_type = fcl::GST_LIBCCD;
  long reference = 0;
  {
    test::AllocationCounter counter;
    for (int k = 0; k < ticks; ++k) {
      fcl::DistanceResultd result;
      fcl::distance(shape.get(), ts, box.get(), tb, request, result);
      (void)w.robot.link_pose(link);
      w.robot.frame_jacobian(link, Eigen::Vector3d::Zero(), J);
      (void)w.robot.frame_bias_acceleration(link, Eigen::Vector3d::Zero());
    }
    reference = counter.count();
  }
  std::printf("FCL + model queries allocate %ld per close pair\n", reference / ticks);
  EXPECT_EQ(allocations, reference);
}

// The collision dampers' row query (SimbodyRobot::frame_jacobian_row, a plant method whose own
// test binary does not count allocations) allocates nothing, into a contiguous or a strided row.
TEST(SceneCollisionDampersAllocation, TheJacobianRowQueryAllocatesNothing) {
  World w;
  const int link = w.robot.link_index("RLEG_LINK5");
  Eigen::RowVectorXd row(w.robot.num_velocities());
  Eigen::MatrixXd C(4, w.robot.num_velocities());
  w.robot.frame_jacobian_row(link, Eigen::Vector3d(0.01, 0.0, -0.1), Eigen::Vector3d::UnitZ(), row);
  long allocations = 0;
  {
    test::AllocationCounter counter;
    for (int k = 0; k < 20; ++k) {
      w.robot.frame_jacobian_row(link, Eigen::Vector3d(0.01, 0.0, -0.1), Eigen::Vector3d::UnitZ(),
                                 row);
      w.robot.frame_jacobian_row(link, Eigen::Vector3d::Zero(), -Eigen::Vector3d::UnitX(),
                                 C.row(2));
    }
    allocations = counter.count();
  }
  EXPECT_EQ(allocations, 0);
  EXPECT_GT(row.cwiseAbs().maxCoeff(), 0.0);
}

}  // namespace
}  // namespace mindstep::controller
