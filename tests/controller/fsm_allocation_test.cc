// Fsm::tick and the way-point commands run in the control loop and must not touch the heap. This
// binary wraps the C allocation functions (operator new and Eigen's allocations end there) with
// counters, drives the FSM through the whole stair plan and counts what the loop allocated.

#include <gtest/gtest.h>
#include <malloc.h>

#include <atomic>
#include <cstddef>

#include "controller/fsm.h"
#include "support/shared_data.h"

extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* ptr, std::size_t size);
void* __libc_memalign(std::size_t alignment, std::size_t size);
}

namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};
void count() {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1);
}
}  // namespace

extern "C" {
void* malloc(std::size_t size) {
  count();
  return __libc_malloc(size);
}
void* calloc(std::size_t n, std::size_t size) {
  count();
  return __libc_calloc(n, size);
}
void* realloc(void* ptr, std::size_t size) {
  count();
  return __libc_realloc(ptr, size);
}
void* memalign(std::size_t alignment, std::size_t size) {
  count();
  return __libc_memalign(alignment, size);
}
void* aligned_alloc(std::size_t alignment, std::size_t size) {
  count();
  return __libc_memalign(alignment, size);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t size) {
  count();
  *out = __libc_memalign(alignment, size);
  return *out == nullptr ? 12 /* ENOMEM */ : 0;
}
}

namespace mindstep::controller {
namespace {

TEST(FsmAllocation, CounterSeesAnEigenAllocation) {
  g_allocations = 0;
  g_counting = true;
  Eigen::VectorXd v(1000);
  v.setOnes();
  g_counting = false;
  EXPECT_GT(g_allocations.load(), 0);
  EXPECT_EQ(v.sum(), 1000.0);
}

TEST(FsmAllocation, TickAllocatesNothingOverAWholePlan) {
  const auto root = mindstep::test::source_dir();
  const robot::RobotModel robot = robot::load_robot(root / "models/hrp2/robot.yaml");
  const robot::Scene scene = robot::load_scene(root / "models/scenes/stair.yaml", robot);
  const ContactPlan plan = load_contact_plan(root / "models/plans/stair.yaml");
  Fsm fsm(plan, robot, scene);
  FsmInput in(robot);
  in.normal_force.setConstant(100.0);
  FsmOutput out = fsm.make_output();

  g_allocations = 0;
  g_counting = true;
  // Every phase, with commands, pause/resume and forced steps (each transition is forced after
  // the link moved a little so that both way-point sub-states are exercised).
  int ticks = 0;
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
  g_counting = false;
  EXPECT_EQ(fsm.phase(), FsmPhase::Done);
  EXPECT_GT(ticks, 100);
  EXPECT_EQ(g_allocations.load(), 0) << "over " << ticks << " ticks";
}

}  // namespace
}  // namespace mindstep::controller
