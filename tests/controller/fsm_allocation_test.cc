// Fsm::tick and the way-point commands run in the control loop and must not touch the heap. This
// binary wraps the C allocation functions (operator new and Eigen's allocations end there) with
// counters, drives the FSM through the whole stair plan and counts what the loop allocated.

#include <gtest/gtest.h>

#include <atomic>
#include <cstddef>

#include "controller/fsm.h"
#include "support/allocation_counter.h"
#include "support/shared_data.h"

namespace mindstep::controller {
namespace {

TEST(FsmAllocation, CounterSeesAnEigenAllocation) {
  long seen = 0;
  Eigen::VectorXd v;
  {
    test::AllocationCounter counter;
    v.resize(1000);
    v.setOnes();
    seen = counter.count();
  }
  EXPECT_GT(seen, 0);
  EXPECT_EQ(v.sum(), 1000.0);
}

TEST(FsmAllocation, TickAllocatesNothingOverAWholePlan) {
  const auto root = mindstep::test::source_dir();
  const robot::RobotModel robot = robot::load_robot(root / "models/hrp2/robot.yaml");
  const robot::Scene scene = robot::load_scene(root / "models/scenes/stair.yaml", robot);
  const plans::ContactPlan plan = plans::load_contact_plan(root / "models/plans/stair.yaml");
  Fsm fsm(plan, robot, scene);
  FsmInput in(robot);
  in.normal_force.setConstant(100.0);
  // Soles facing down, so that "Shift CoM" builds its support polygon (the guard's hull).
  const Eigen::Matrix3d down = Eigen::Vector3d(1.0, -1.0, -1.0).asDiagonal();
  for (Eigen::Matrix3d& r : in.surface_rotation) r = down;
  FsmOutput out = fsm.make_output();

  long allocations = 0;
  int ticks = 0;
  {
    test::AllocationCounter counter;
    // Every phase, with commands, pause/resume and forced steps (each transition is forced after
    // the link moved a little so that both way-point sub-states are exercised).
    while (fsm.phase() != FsmPhase::Done && ticks < 10000) {
      in.time += 0.005;
      in.has_command = (ticks % 2) == 0;
      in.command = (ticks % 3) - 1;
      if (out.moving_surface >= 0) {
        const auto m = static_cast<std::size_t>(out.moving_surface);
        in.surface_velocity[m] = 10.0 * (out.moving_target_position - in.surface_position[m]);
        in.surface_position[m] += 0.005 * in.surface_velocity[m];
      }
      if (ticks % 50 == 10) fsm.request_pause();
      if (ticks % 50 == 20) fsm.request_resume();
      if (ticks % 50 == 49) fsm.request_next_step();
      fsm.tick(in, out);
      ++ticks;
    }
    allocations = counter.count();
  }
  EXPECT_EQ(fsm.phase(), FsmPhase::Done);
  EXPECT_GT(ticks, 100);
  EXPECT_EQ(allocations, 0) << "over " << ticks << " ticks";
}

}  // namespace
}  // namespace mindstep::controller
