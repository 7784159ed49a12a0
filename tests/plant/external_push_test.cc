// External pushes on the plant: the momentum a push gives the free-floating robot, read back from
// Simbody's own mass properties (system momentum about the ground origin), against the impulse
// F·T (linear) and the sum of r_p × F·h over the pushed steps (angular); nothing outside the
// window; the window's rounding to whole steps; schedule validation.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "plant/external_push_force.h"
#include "plant/plant_simulation.h"
#include "plant_fixtures.h"

namespace mindstep::plant {
namespace {

using ::testing::HasSubstr;

Eigen::Vector3d to_eigen(const SimTK::Vec3& v) { return {v[0], v[1], v[2]}; }

struct Momentum {
  Eigen::Vector3d angular;  // about the ground origin, N·m·s
  Eigen::Vector3d linear;   // N·s
};

Momentum momentum(const PlantSimulation& sim) {
  const SimTK::SpatialVec m =
      sim.robot().matter().calcSystemMomentumAboutGroundOrigin(sim.robot().state());
  return {to_eigen(m[0]), to_eigen(m[1])};
}

// The robot 1 m up, half sitting, nothing to touch.
PlantSimulation free_robot(const robot::RobotModel& model, const Eigen::Vector3d& gravity,
                           const std::vector<ExternalPush>& pushes = {}) {
  PlantConfig config;
  config.robot.gravity = gravity;
  config.pushes = pushes;
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.translation().z() = 1.0;
  return PlantSimulation(model, test::empty_scene(base, model.half_sitting), config);
}

ExternalPush push(const std::string& link, double start, double duration, const Eigen::Vector3d& f,
                  const Eigen::Vector3d& point = Eigen::Vector3d::Zero()) {
  ExternalPush p;
  p.link = link;
  p.start_s = start;
  p.duration_s = duration;
  p.force_n = f;
  p.point_m = point;
  return p;
}

struct LinearRun {
  Eigen::Vector3d error_p;    // Δp - (F·T + m·g·t), N·s
  Eigen::Vector3d error_com;  // m·v_com - (F·T + m·g·t), N·s
  int pushed_steps = 0;
};

// 0.2 s of a free robot under gravity, pushed by `force` on the waist during [0.05, 0.15) s.
LinearRun linear_run(const robot::RobotModel& model, const Eigen::Vector3d& force, double h) {
  const Eigen::Vector3d g(0, 0, -9.81);
  PlantConfig config;
  config.time_step = h;
  config.robot.gravity = g;
  config.pushes = {push("WAIST", 0.05, 0.1, force)};
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.translation().z() = 1.0;
  PlantSimulation sim(model, test::empty_scene(base, model.half_sitting), config);
  const double m = sim.robot().total_mass();
  const Momentum p0 = momentum(sim);
  EXPECT_LT(p0.linear.norm(), 1e-12);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(sim.robot().num_joints());
  LinearRun run;
  const int steps = static_cast<int>(std::lround(0.2 / h));
  const int first = static_cast<int>(std::lround(0.05 / h)),
            end = static_cast<int>(std::lround(0.15 / h));
  for (int k = 0; k < steps; ++k) {
    EXPECT_EQ(sim.step(zero), StepStatus::Ok);
    if (sim.state().push_force.norm() > 0.0) {
      ++run.pushed_steps;
      EXPECT_EQ(sim.state().push_force, force) << "step " << k;
      EXPECT_GE(k, first);
      EXPECT_LT(k, end);
    }
  }
  const Eigen::Vector3d expected = force * 0.1 + m * g * (steps * h);
  run.error_p = momentum(sim).linear - p0.linear - expected;
  // The same through the CoM velocity (m·v_com), a second reading of the mass properties.
  Eigen::MatrixXd J(3, sim.robot().num_velocities());
  sim.robot().com_jacobian(J);
  const dynamics::FloatingBaseState& s = sim.state().robot;
  Eigen::VectorXd nu(sim.robot().num_velocities());
  nu << s.base_linear_velocity, s.base_angular_velocity, s.joint_velocities;
  run.error_com = m * J * nu - expected;
  return run;
}

// Under gravity, with the joints' damping, friction and stops acting (internal forces: they move
// momentum between links, not out of the system): Δp = F·T + m·g·t, joint torques held at zero.
// The scheme (u from udot at q0, the momentum read at q1) conserves momentum only to first order
// in h, through the limbs swinging against the pushed waist: ~1e-3 of the 7.6 N·s impulse at
// 1 ms, halved at 0.5 ms. A push off by a single step would be off by 1 % of it, at any h.
TEST(ExternalPushTest, APushGivesTheFreeRobotItsImpulseAsLinearMomentum) {
  const robot::RobotModel model = test::hrp2_model();
  const Eigen::Vector3d force(40.0, -25.0, 60.0);
  const double impulse = (force * 0.1).norm();
  const LinearRun coarse = linear_run(model, force, 1e-3);
  const LinearRun fine = linear_run(model, force, 5e-4);
  EXPECT_EQ(coarse.pushed_steps, 100);
  EXPECT_EQ(fine.pushed_steps, 200);
  EXPECT_LT(coarse.error_p.norm(), 2e-3 * impulse) << coarse.error_p.transpose();
  EXPECT_LT(coarse.error_com.norm(), 2e-3 * impulse) << coarse.error_com.transpose();
  EXPECT_LT(fine.error_p.norm(), 0.6 * coarse.error_p.norm())
      << "not first order: " << fine.error_p.transpose() << " vs " << coarse.error_p.transpose();
  std::printf("linear momentum error: %.3g N·s at 1 ms, %.3g N·s at 0.5 ms (impulse %.3f N·s)\n",
              coarse.error_p.norm(), fine.error_p.norm(), impulse);
}

// No gravity, a push on the chest at a point 0.1 m to the side and 0.2 m above its origin: the
// angular momentum about the ground origin changes by Σ_k h · r_p(t_k) × F over the pushed steps
// (r_p read from the link's pose before each step), which differs from the CoM-centred r × F
// of a push at the CoM; the linear momentum by F·T.
TEST(ExternalPushTest, APushOffTheCentreOfMassGivesItsMomentAsAngularMomentum) {
  const robot::RobotModel model = test::hrp2_model();
  const Eigen::Vector3d force(0.0, 30.0, -10.0);
  const Eigen::Vector3d point(0.05, 0.1, 0.2);
  PlantSimulation sim =
      free_robot(model, Eigen::Vector3d::Zero(), {push("CHEST_LINK1", 0.02, 0.05, force, point)});
  const int link = sim.robot().link_index("CHEST_LINK1");
  const Eigen::Vector3d com0 = sim.robot().center_of_mass();
  const Momentum p0 = momentum(sim);
  EXPECT_LT(p0.angular.norm(), 1e-12);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(sim.robot().num_joints());
  Eigen::Vector3d expected_l = Eigen::Vector3d::Zero();
  const double h = sim.config().time_step;
  for (int k = 0; k < 100; ++k) {
    const Eigen::Vector3d r = sim.robot().link_pose(link) * point;
    ASSERT_EQ(sim.step(zero), StepStatus::Ok);
    if (k >= 20 && k < 70) expected_l += h * r.cross(force);
  }
  const Momentum p1 = momentum(sim);
  const Eigen::Vector3d impulse = force * 0.05;
  EXPECT_LT((p1.linear - p0.linear - impulse).norm(), 1e-3 * impulse.norm());
  // The moment arm is ~1.2 m (chest height): |ΔL| ~ 1.5 N·m·s; the push point moves by
  // millimetres, so the sum and r0 × F·T agree to ~1 %, and the scheme's error is far below.
  const Eigen::Vector3d dl = p1.angular - p0.angular;
  EXPECT_LT((dl - expected_l).norm(), 1e-3 * expected_l.norm())
      << "dL " << dl.transpose() << " expected " << expected_l.transpose();
  // The point matters: the same impulse through the initial CoM would give c0 × F·T.
  EXPECT_GT((dl - com0.cross(impulse)).norm(), 0.05);
}

// A push whose window lies after the run, or has zero length, changes nothing: the final state
// is bit-identical to a run without a schedule.
TEST(ExternalPushTest, APushOutsideItsWindowAppliesNothing) {
  const robot::RobotModel model = test::hrp2_model();
  const Eigen::Vector3d g(0, 0, -9.81);
  PlantSimulation plain = free_robot(model, g);
  PlantSimulation later = free_robot(
      model, g, {push("WAIST", 0.3, 0.1, {100, 0, 0}), push("WAIST", 0.1, 0.0, {0, 100, 0})});
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(plain.robot().num_joints());
  for (int k = 0; k < 300; ++k) {  // ends at t = 0.3 s, the start of the first window
    plain.step(zero);
    later.step(zero);
    ASSERT_EQ(later.state().push_force, Eigen::Vector3d::Zero()) << "step " << k;
  }
  const dynamics::FloatingBaseState& a = plain.state().robot;
  const dynamics::FloatingBaseState& b = later.state().robot;
  EXPECT_EQ(a.base_position, b.base_position);
  EXPECT_EQ(a.base_linear_velocity, b.base_linear_velocity);
  EXPECT_EQ(a.base_angular_velocity, b.base_angular_velocity);
  EXPECT_EQ(a.joint_positions, b.joint_positions);
  EXPECT_EQ(a.joint_velocities, b.joint_velocities);
  // One more step enters the window.
  later.step(zero);
  EXPECT_EQ(later.state().push_force, Eigen::Vector3d(100, 0, 0));
}

// Windows are whole steps: [5.0, 5.1) s is steps 5000..5099 whatever the rounding of 5.0 + 0.1;
// overlapping pushes add; a reset starts the schedule's clock again.
TEST(ExternalPushTest, WindowsAreRoundedToWholeStepsAndOverlappingPushesAdd) {
  const robot::RobotModel model = test::hrp2_model();
  PlantSimulation sim = free_robot(model, Eigen::Vector3d::Zero());
  sim.set_pushes({push("WAIST", 5.0, 0.1, {1, 0, 0}), push("CHEST_LINK1", 0.3, 0.07, {0, 2, 0}),
                  push("WAIST", 0.35, 0.1, {0, 0, 4})});
  const ExternalPushForce& f = sim.pushes();
  EXPECT_EQ(f.first_step(0), 5000);
  EXPECT_EQ(f.end_step(0), 5100);
  EXPECT_EQ(f.first_step(1), 300);
  EXPECT_EQ(f.end_step(1), 370);
  EXPECT_EQ(f.total_force(4999), Eigen::Vector3d::Zero());
  EXPECT_EQ(f.total_force(5099), Eigen::Vector3d(1, 0, 0));
  EXPECT_EQ(f.total_force(5100), Eigen::Vector3d::Zero());
  EXPECT_EQ(f.total_force(360), Eigen::Vector3d(0, 2, 4));
  EXPECT_EQ(f.total_force(370), Eigen::Vector3d(0, 0, 4));
  EXPECT_EQ(f.total_force(449), Eigen::Vector3d(0, 0, 4));
  EXPECT_EQ(f.total_force(450), Eigen::Vector3d::Zero());
  EXPECT_DOUBLE_EQ(f.schedule()[1].impulse().y(), 0.14);
}

TEST(ExternalPushTest, BadSchedulesAreRefusedWithTheFieldAndValue) {
  const robot::RobotModel model = test::hrp2_model();
  PlantSimulation sim =
      free_robot(model, Eigen::Vector3d::Zero(), {push("WAIST", 0.0, 0.1, {1, 0, 0})});
  const auto message = [&](const ExternalPush& p) -> std::string {
    try {
      sim.set_pushes({push("WAIST", 1.0, 0.1, {0, 1, 0}), p});
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "no error";
  };
  const std::string unknown = message(push("BODY", 1.0, 0.1, {1, 0, 0}));
  EXPECT_THAT(unknown, HasSubstr("pushes[1].link: 'BODY' is not a link of robot 'hrp2'"));
  EXPECT_THAT(unknown, HasSubstr("WAIST, CHEST_LINK0, CHEST_LINK1"));
  EXPECT_THAT(unknown, HasSubstr("RLEG_LINK5"));
  EXPECT_THAT(message(push("WAIST", 1.0, -0.1, {1, 0, 0})),
              HasSubstr("pushes[1].duration_s: -0.1"));
  EXPECT_THAT(message(push("WAIST", -1.0, 0.1, {1, 0, 0})), HasSubstr("pushes[1].start_s: -1"));
  EXPECT_THAT(message(push("WAIST", NAN, 0.1, {1, 0, 0})), HasSubstr("pushes[1].start_s: nan"));
  EXPECT_THAT(message(push("WAIST", 1.0, INFINITY, {1, 0, 0})),
              HasSubstr("pushes[1].duration_s: inf"));
  EXPECT_THAT(message(push("WAIST", 1.0, 0.1, {1, NAN, 0})),
              HasSubstr("pushes[1].force_n: [1, nan, 0]"));
  EXPECT_THAT(message(push("WAIST", 1.0, 0.1, {1, 0, 0}, {0, 0, INFINITY})),
              HasSubstr("pushes[1].point: [0, 0, inf]"));
  EXPECT_THAT(message(push("", 1.0, 0.1, {1, 0, 0})), HasSubstr("pushes[1].link: empty"));
  // The schedule in force is the one given at construction.
  ASSERT_EQ(sim.pushes().schedule().size(), 1u);
  EXPECT_EQ(sim.pushes().schedule()[0].force_n, Eigen::Vector3d(1, 0, 0));
  // Through the configuration: the same error, named as a PlantConfig field.
  PlantConfig config;
  config.pushes = {push("NOSE", 0.0, 0.1, {1, 0, 0})};
  try {
    PlantSimulation bad(model, test::empty_scene(Eigen::Isometry3d::Identity(), {}), config);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("PlantConfig.pushes[0].link: 'NOSE'"));
  }
}

}  // namespace
}  // namespace mindstep::plant
