// WholeBodyQp::update runs at 1 kHz and must not touch the heap. This binary wraps the C
// allocation functions with counters. SimbodyRobot's queries (Simbody's calcM, calcFrameJacobian,
// ...) allocate internally, which this class cannot change, so the contract checked is: a tick
// allocates exactly what the model queries it makes allocate (measured on a separate model with
// the same sequence of calls), i.e. the assembly, the solve and the hold paths allocate nothing.
// FCL's distance queries allocate too, so the self-collision dampers are off here.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>

#include "controller/whole_body_qp.h"
#include "support/allocation_counter.h"
#include "support/shared_data.h"

namespace mindstep::controller {
namespace {

int index_of(const std::vector<robot::ContactSurface>& surfaces, const std::string& name) {
  for (std::size_t i = 0; i < surfaces.size(); ++i) {
    if (surfaces[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

// Allocations of the model queries of one tick with `contacts` contacts and `moving` surfaces.
long query_allocations(dynamics::SimbodyRobot& m, const robot::RobotModel& robot,
                       const dynamics::FloatingBaseState& state, int contacts, int moving) {
  Eigen::MatrixXd M(m.num_velocities(), m.num_velocities());
  Eigen::MatrixXd J(6, m.num_velocities());
  Eigen::VectorXd h(m.num_velocities());
  const robot::ContactSurface& s = robot.surfaces[0];
  const int link = m.link_index(s.frame);
  test::AllocationCounter counter;
  m.set_state(state);
  m.mass_matrix(M);
  m.bias_forces(h);
  for (int k = 0; k < contacts + moving; ++k) {
    (void)m.link_pose(link);
    m.frame_jacobian(link, s.pose.translation(), J);
    (void)m.frame_bias_acceleration(link, s.pose.translation());
  }
  (void)m.center_of_mass();
  return counter.count();
}

TEST(WholeBodyQpAllocation, UpdateAllocatesNothingBeyondTheModelQueries) {
  const auto root = mindstep::test::source_dir();
  const robot::RobotModel robot = robot::load_robot(root / "models/hrp2/robot.yaml");
  const robot::Scene scene = robot::load_scene(root / "models/scenes/flat_ground.yaml", robot);
  WholeBodyQpConfig config;
  config.self_collision_avoidance = false;
  config.scene_collision_avoidance = false;  // its FCL queries are counted in its own test
  WholeBodyQp wbc(robot, scene, config);
  WholeBodyQpOutput out = wbc.make_output();

  dynamics::FloatingBaseState state =
      dynamics::FloatingBaseState::zero(static_cast<Eigen::Index>(robot.actuated_joints.size()));
  state.base_position = scene.base_pose.translation();
  state.base_orientation = Eigen::Quaterniond(scene.base_pose.linear());
  state.joint_positions = robot.half_sitting_vector();

  FsmOutput both;
  for (const robot::InitialContact& c : scene.initial_contacts) {
    ActiveContact a;
    a.robot_surface = index_of(robot.surfaces, c.robot_surface);
    a.scene_surface = index_of(scene.surfaces, c.scene_surface);
    both.active_contacts.push_back(a);
  }
  both.com_target = Eigen::Vector3d(0.0, 0.0, 0.7);
  both.posture_base_target = scene.base_pose;
  both.posture_joint_target = robot.half_sitting_vector();
  FsmOutput single = both;
  single.active_contacts.resize(1);
  single.moving_surface = both.active_contacts[1].robot_surface;
  single.moving_target_position = Eigen::Vector3d(0.0, -0.1, 0.05);

  wbc.update(state, both, out);  // warm-up (first use of every path)
  wbc.update(state, single, out);
  ASSERT_EQ(out.status, WbcStatus::kOk);

  dynamics::SimbodyRobot reference(robot);
  (void)query_allocations(reference, robot, state, 2, 0);  // warm-up
  const long per_double = query_allocations(reference, robot, state, 2, 0);
  const long per_single = query_allocations(reference, robot, state, 1, 1);

  dynamics::FloatingBaseState bad = state;
  bad.joint_velocities[0] = std::numeric_limits<double>::quiet_NaN();
  long allocations = 0;
  long hold_allocations = 0;
  int ok = 0;
  int ticks_double = 0;
  int ticks_single = 0;
  {
    test::AllocationCounter counter;
    for (int k = 0; k < 200; ++k) {
      state.joint_velocities.setConstant(0.01 * std::sin(0.1 * k));
      const bool two = k % 2 == 0;
      wbc.update(state, two ? both : single, out);
      (two ? ticks_double : ticks_single)++;
      if (out.status == WbcStatus::kOk) ++ok;
    }
    allocations = counter.count();
  }
  {
    test::AllocationCounter counter;
    for (int k = 0; k < 10; ++k) wbc.update(bad, both, out);
    hold_allocations = counter.count();
  }
  EXPECT_EQ(out.status, WbcStatus::kInvalidState);
  EXPECT_EQ(ok, 200);
  std::printf("model queries allocate %ld (double support) / %ld (single + moving) per tick\n",
              per_double, per_single);
  EXPECT_EQ(allocations, ticks_double * per_double + ticks_single * per_single);
  EXPECT_EQ(hold_allocations, 0);
}

}  // namespace
}  // namespace mindstep::controller
