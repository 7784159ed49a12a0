// The balance monitor on synthetic measurements (each criterion, its threshold, the latch), and
// in closed loop: a 60 N·s shove of the standing robot's waist fells it, and the controller says
// so, naming how, while the CoM is still above half its height (long before a plant would stop
// answering).

#include "controller/balance_monitor.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <stdexcept>

#include "closed_loop.h"

namespace mindstep::controller {
namespace {

struct Fixture {
  plans::ContactPlan plan;
  FsmInput in;
  FsmOutput out;
  Fixture() {
    plan.states.resize(2);
    plan.states[0].com = Eigen::Vector3d(0.0, 0.0, 0.80);
    plan.states[1].com = Eigen::Vector3d(0.3, 0.0, 0.70);  // the lowest
    in.surface_position.assign(2, Eigen::Vector3d::Zero());
    in.com = Eigen::Vector3d(0.1, 0.0, 0.78);
    ActiveContact c;
    c.robot_surface = 1;
    c.pose.translation() = Eigen::Vector3d(0.2, -0.1, 0.0);
    in.surface_position[1] = c.pose.translation();
    out.active_contacts = {c};
    out.target_state = 1;
    out.phase = FsmPhase::ShiftCom;
  }
};

Eigen::Vector3d tilted(double angle) {
  return Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitY()) * Eigen::Vector3d::UnitZ();
}

TEST(BalanceMonitor, EachCriterionAtItsThreshold) {
  const BalanceMonitorConfig config;  // 0.6 rad, 0.15 m, 0.10 m
  {
    Fixture f;
    BalanceMonitor m(f.plan, config);
    m.check(f.in, tilted(0.59), f.out);
    EXPECT_FALSE(m.report().lost());
    f.in.time = 2.5;
    m.check(f.in, tilted(0.61), f.out);
    ASSERT_EQ(m.report().loss, BalanceLoss::BaseTilted);
    EXPECT_NEAR(m.report().value, 0.61, 1e-12);
    EXPECT_EQ(m.report().time, 2.5);
    EXPECT_EQ(m.report().target_state, 1);
    EXPECT_EQ(m.report().phase, FsmPhase::ShiftCom);
    EXPECT_EQ(describe(m.report(), robot::RobotModel{}),
              "base tipped over at t = 2.500 s in plan state 1 (Shift CoM): base tilted 0.61 rad");
  }
  {
    Fixture f;
    BalanceMonitor m(f.plan, config);
    f.in.com.z() = 0.70 - 0.149;
    m.check(f.in, Eigen::Vector3d::UnitZ(), f.out);
    EXPECT_FALSE(m.report().lost());
    f.in.com.z() = 0.70 - 0.151;
    m.check(f.in, Eigen::Vector3d::UnitZ(), f.out);
    ASSERT_EQ(m.report().loss, BalanceLoss::ComDropped);
    EXPECT_NEAR(m.report().value, 0.151, 1e-12);
  }
  {
    Fixture f;
    BalanceMonitor m(f.plan, config);
    f.in.surface_position[1] += Eigen::Vector3d(0.06, 0.079, 0.0);  // 0.0991 m
    m.check(f.in, Eigen::Vector3d::UnitZ(), f.out);
    EXPECT_FALSE(m.report().lost());
    f.in.surface_position[1] += Eigen::Vector3d(0.0, 0.002, 0.0);
    m.check(f.in, Eigen::Vector3d::UnitZ(), f.out);
    ASSERT_EQ(m.report().loss, BalanceLoss::ContactSlipped);
    EXPECT_EQ(m.report().surface, 1);
    robot::RobotModel robot;
    robot.surfaces.resize(2);
    robot.surfaces[1].name = "RightSole";
    EXPECT_EQ(describe(m.report(), robot),
              "contact slid or lifted off its placement at t = 0.000 s in plan state 1 (Shift "
              "CoM): RightSole 0.101 m from its placement");
    // A surface that is not in the constraint set may be anywhere.
    Fixture g;
    BalanceMonitor n(g.plan, config);
    g.in.surface_position[0] = Eigen::Vector3d(5.0, 5.0, 5.0);
    n.check(g.in, Eigen::Vector3d::UnitZ(), g.out);
    EXPECT_FALSE(n.report().lost());
  }
}

TEST(BalanceMonitor, TheFirstLossIsKept) {
  Fixture f;
  BalanceMonitor m(f.plan);
  f.in.time = 1.0;
  f.in.com.z() = 0.4;
  m.check(f.in, Eigen::Vector3d::UnitZ(), f.out);
  f.in.time = 1.1;
  m.check(f.in, tilted(1.5), f.out);
  EXPECT_EQ(m.report().loss, BalanceLoss::ComDropped);
  EXPECT_EQ(m.report().time, 1.0);
}

TEST(BalanceMonitor, RejectsBadConfig) {
  Fixture f;
  BalanceMonitorConfig c;
  c.max_tilt = 0.0;
  EXPECT_THROW(BalanceMonitor(f.plan, c), std::invalid_argument);
  c = {};
  c.max_com_drop = std::nan("");
  EXPECT_THROW(BalanceMonitor(f.plan, c), std::invalid_argument);
}

TEST(BalanceMonitorClosedLoop, AShoveThatFellsTheRobotIsReportedBeforeItIsDown) {
  plant::PlantConfig plant_config;
  plant::ExternalPush shove;
  shove.link = "WAIST";
  shove.start_s = 1.0;
  shove.duration_s = 0.1;
  shove.force_n = Eigen::Vector3d(600.0, 0.0, 0.0);  // 60 N·s, 3x the largest survived
  plant_config.pushes = {shove};
  test::ClosedLoop loop("flat_ground", "flat_stand.yaml");
  climb::ClosedLoop shoved(test::ClosedLoop::models(), "flat_ground", loop.plan, {}, plant_config);
  double reported = -1.0, com_then = 0.0;
  for (int k = 0; k < 5000 && shoved.sim.robot().center_of_mass().z() > 0.3; ++k) {
    shoved.step();
    if (reported < 0.0 && shoved.out.balance.lost()) {
      reported = shoved.sim.state().time;
      com_then = shoved.sim.robot().center_of_mass().z();
    }
  }
  ASSERT_GE(reported, 1.0) << "no fall reported";
  std::printf(
      "fall reported at t = %.3f s (%s, %.3f), CoM %.3f m; the CoM went below 0.3 m at "
      "t = %.3f s\n",
      reported, to_string(shoved.out.balance.loss), shoved.out.balance.value, com_then,
      shoved.sim.state().time);
  EXPECT_GT(com_then, 0.4);
  EXPECT_LT(reported, 2.5);
}

}  // namespace
}  // namespace mindstep::controller
