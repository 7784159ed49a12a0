#include "controller/whole_body_qp.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>

#include "dynamics/simbody_robot.h"
#include "plant/plant_simulation.h"
#include "support/shared_data.h"

namespace mindstep::controller {
namespace {

using ::testing::HasSubstr;

struct World {
  robot::RobotModel robot;
  robot::Scene scene;
  explicit World(const std::string& name)
      : robot(robot::load_robot(mindstep::test::source_dir() / "models/hrp2/robot.yaml")),
        scene(robot::load_scene(mindstep::test::source_dir() / "models/scenes" / (name + ".yaml"),
                                robot)) {}
  int robot_surface(const std::string& name) const {
    for (std::size_t i = 0; i < robot.surfaces.size(); ++i) {
      if (robot.surfaces[i].name == name) return static_cast<int>(i);
    }
    return -1;
  }
  int scene_surface(const std::string& name) const {
    for (std::size_t i = 0; i < scene.surfaces.size(); ++i) {
      if (scene.surfaces[i].name == name) return static_cast<int>(i);
    }
    return -1;
  }
  dynamics::FloatingBaseState initial_state() const {
    dynamics::FloatingBaseState s =
        dynamics::FloatingBaseState::zero(static_cast<Eigen::Index>(robot.actuated_joints.size()));
    s.base_position = scene.base_pose.translation();
    s.base_orientation = Eigen::Quaterniond(scene.base_pose.linear());
    for (const auto& [joint, value] : scene.posture) {
      s.joint_positions[static_cast<Eigen::Index>(robot.actuated_index(joint))] = value;
    }
    return s;
  }
};

Eigen::Isometry3d surface_pose(const dynamics::SimbodyRobot& model,
                               const robot::ContactSurface& s) {
  return model.link_pose(model.link_index(s.frame)) * s.pose;
}

// Smooth 0 -> 1 ramp (cubic smoothstep) of x clamped to [0, 1]: targets that start and end at rest.
double smoothstep(double x) {
  x = std::clamp(x, 0.0, 1.0);
  return x * x * (3.0 - 2.0 * x);
}

// Takes `surface` out of the contact set and makes it the moving link, holding `orientation`.
void release_contact(FsmOutput& targets, int surface, const Eigen::Quaterniond& orientation) {
  targets.active_contacts.erase(
      std::remove_if(targets.active_contacts.begin(), targets.active_contacts.end(),
                     [&](const ActiveContact& c) { return c.robot_surface == surface; }),
      targets.active_contacts.end());
  targets.moving_surface = surface;
  targets.moving_target_orientation = orientation;
}

// Targets of quiet standing on the scene's initial contacts, at the model's current state.
FsmOutput standing_targets(const World& w, const dynamics::SimbodyRobot& model) {
  FsmOutput t;
  for (const robot::InitialContact& c : w.scene.initial_contacts) {
    ActiveContact a;
    a.robot_surface = w.robot_surface(c.robot_surface);
    a.scene_surface = w.scene_surface(c.scene_surface);
    a.pose = surface_pose(model, w.robot.surface(c.robot_surface));
    t.active_contacts.push_back(a);
  }
  t.com_target = model.center_of_mass();
  t.posture_base_target = w.scene.base_pose;
  t.posture_joint_target = w.robot.half_sitting_vector();
  return t;
}

// Checks the solution of one tick against an independent model: full equations of motion through
// Simbody's inverse dynamics and per-corner Jacobians, the contact acceleration constraint, the
// friction cones and the torque limits.
void expect_consistent(const World& w, const WholeBodyQp& wbc,
                       const dynamics::FloatingBaseState& state, const FsmOutput& targets,
                       const WholeBodyQpOutput& out) {
  ASSERT_EQ(out.status, WbcStatus::kOk) << qp::to_string(out.qp_status);
  dynamics::SimbodyRobot ref(w.robot);
  ref.set_state(state);
  const int nv = ref.num_velocities();
  const int n = ref.num_joints();
  Eigen::VectorXd nu(nv);
  state.generalized_velocity(nu);

  Eigen::VectorXd tau_gen(nv);
  ref.inverse_dynamics(out.acceleration, tau_gen);
  Eigen::VectorXd residual = tau_gen;
  residual.tail(n) -= out.torque;
  Eigen::MatrixXd J(6, nv);
  double normal_sum = 0.0;
  ASSERT_EQ(out.num_contacts, static_cast<int>(targets.active_contacts.size()));
  for (int c = 0; c < out.num_contacts; ++c) {
    const ContactForces& cf = out.contacts[static_cast<std::size_t>(c)];
    const robot::ContactSurface& s = w.robot.surfaces[static_cast<std::size_t>(cf.robot_surface)];
    const int link = ref.link_index(s.frame);
    const auto corners = s.corners_in_frame();
    for (std::size_t k = 0; k < 4; ++k) {
      ref.frame_jacobian(link, corners[k], J);
      residual -= J.topRows<3>().transpose() * cf.corner_force[k];
      EXPECT_LT((ref.link_pose(link) * corners[k] - cf.corner_position[k]).norm(), 1e-12);
      // Inside the friction cone of the scene surface (the pyramid is inscribed in it).
      const double fn = cf.corner_force[k].dot(cf.normal);
      const double ft = (cf.corner_force[k] - fn * cf.normal).norm();
      EXPECT_GE(fn, -1e-9) << "contact " << c << " corner " << k;
      EXPECT_LE(ft, cf.friction * fn + 1e-9) << "contact " << c << " corner " << k;
      normal_sum += fn;
    }
    // Non-sliding: J a + Jdot nu = -damping J nu at the surface origin.
    ref.frame_jacobian(link, s.pose.translation(), J);
    const Eigen::Matrix<double, 6, 1> bias =
        ref.frame_bias_acceleration(link, s.pose.translation());
    const Eigen::Matrix<double, 6, 1> contact_residual =
        J * out.acceleration + bias + wbc.config().contact_damping * (J * nu);
    EXPECT_LT(contact_residual.norm(), 1e-8 * (1.0 + bias.norm() + (J * nu).norm()))
        << "contact " << c;
  }
  EXPECT_LT(residual.norm(), 1e-8 * tau_gen.norm()) << residual.transpose();
  EXPECT_GT(normal_sum, 0.0);
  for (int j = 0; j < n; ++j) {
    EXPECT_LE(std::abs(out.torque[j]), wbc.torque_limits()[j] * (1.0 + 1e-9)) << "joint " << j;
  }
}

TEST(WholeBodyQpTest, DerivedTorquesSatisfyTheEquationsOfMotionInDoubleSupport) {
  const World w("flat_ground");
  WholeBodyQp wbc(w.robot, w.scene);
  WholeBodyQpOutput out = wbc.make_output();
  dynamics::FloatingBaseState state = w.initial_state();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (Eigen::Index j = 0; j < state.joint_velocities.size(); ++j) {
    state.joint_velocities[j] = 0.3 * u(rng);
  }
  state.base_linear_velocity = Eigen::Vector3d(0.05 * u(rng), 0.05 * u(rng), 0.02 * u(rng));
  state.base_angular_velocity = Eigen::Vector3d(0.1 * u(rng), 0.1 * u(rng), 0.1 * u(rng));
  dynamics::SimbodyRobot ref(w.robot);
  ref.set_state(state);
  FsmOutput targets = standing_targets(w, ref);
  targets.com_target += Eigen::Vector3d(0.02, -0.03, -0.01);
  wbc.update(state, targets, out);
  expect_consistent(w, wbc, state, targets, out);
  EXPECT_EQ(out.num_variables, ref.num_velocities() + 32);
  EXPECT_EQ(out.num_equalities, 18);
  // Torque rows plus the self-collision rows of the pairs inside the influence distance.
  EXPECT_GE(out.num_inequalities, ref.num_joints());
  // The weight is carried (CoM acceleration is bounded by the PD, far below g).
  const double fz = out.contacts[0].force.z() + out.contacts[1].force.z();
  EXPECT_NEAR(fz, ref.total_mass() * 9.81, 0.5 * ref.total_mass() * 9.81);
}

TEST(WholeBodyQpTest, SingleSupportWithAMovingFootSatisfiesTheEquationsOfMotion) {
  const World w("flat_ground");
  WholeBodyQp wbc(w.robot, w.scene);
  WholeBodyQpOutput out = wbc.make_output();
  dynamics::FloatingBaseState state = w.initial_state();
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (Eigen::Index j = 0; j < state.joint_velocities.size(); ++j) {
    state.joint_velocities[j] = 0.2 * u(rng);
  }
  dynamics::SimbodyRobot ref(w.robot);
  ref.set_state(state);
  FsmOutput targets = standing_targets(w, ref);
  const int left = w.robot_surface("LeftSole");
  const int right = w.robot_surface("RightSole");
  const Eigen::Isometry3d left_pose = surface_pose(ref, w.robot.surface("LeftSole"));
  release_contact(targets, left, Eigen::Quaterniond(left_pose.linear()));
  ASSERT_EQ(targets.active_contacts.size(), 1u);
  ASSERT_EQ(targets.active_contacts[0].robot_surface, right);
  targets.moving_target_position = left_pose.translation() + Eigen::Vector3d(0.0, 0.0, 0.05);
  targets.com_target = surface_pose(ref, w.robot.surface("RightSole")).translation();
  targets.com_target.z() = ref.center_of_mass().z();
  wbc.update(state, targets, out);
  expect_consistent(w, wbc, state, targets, out);
  EXPECT_EQ(out.num_variables, ref.num_velocities() + 16);
  // The moving sole is accelerated upward (its PD target is 5 cm above it).
  Eigen::MatrixXd J(6, ref.num_velocities());
  const robot::ContactSurface& ls = w.robot.surface("LeftSole");
  ref.frame_jacobian(ref.link_index(ls.frame), ls.pose.translation(), J);
  const Eigen::Vector3d a =
      (J * out.acceleration).head<3>() +
      ref.frame_bias_acceleration(ref.link_index(ls.frame), ls.pose.translation()).head<3>();
  EXPECT_GT(a.z(), 0.5);
  EXPECT_NEAR(out.moving_position_error, 0.05, 1e-9);
  EXPECT_LT(out.moving_orientation_error, 1e-9);
}

struct LoopResult {
  double max_height_error = 0.0;  // m, base height vs its initial value
  double max_tilt = 0.0;          // rad
  int failures = 0;               // ticks with status != kOk
  int max_iterations = 0;
  Eigen::Vector3d final_com = Eigen::Vector3d::Zero();
};

// Runs the QP controller on the plant at 1 kHz for `seconds`; `com_target(t)` gives the CoM target.
template <typename ComTarget>
LoopResult run_closed_loop(const World& w, double seconds, ComTarget com_target) {
  plant::PlantSimulation sim(w.robot, w.scene);
  WholeBodyQp wbc(w.robot, w.scene);
  WholeBodyQpOutput out = wbc.make_output();
  dynamics::SimbodyRobot probe(w.robot);  // measurement only: CoM of the plant's state
  probe.set_state(sim.state().robot);
  FsmOutput targets = standing_targets(w, probe);
  const Eigen::Vector3d com0 = probe.center_of_mass();
  const double z0 = sim.state().robot.base_position.z();
  LoopResult r;
  const int steps = static_cast<int>(std::lround(seconds / sim.config().time_step));
  for (int k = 0; k < steps; ++k) {
    targets.com_target = com_target(sim.state().time, com0);
    wbc.update(sim.state().robot, targets, out);
    if (out.status != WbcStatus::kOk) ++r.failures;
    r.max_iterations = std::max(r.max_iterations, out.iterations);
    sim.step(out.torque);
    const dynamics::FloatingBaseState& s = sim.state().robot;
    r.max_height_error = std::max(r.max_height_error, std::abs(s.base_position.z() - z0));
    const Eigen::Vector3d up = s.base_orientation * Eigen::Vector3d::UnitZ();
    r.max_tilt = std::max(r.max_tilt, std::acos(std::clamp(up.z(), -1.0, 1.0)));
  }
  probe.set_state(sim.state().robot);
  r.final_com = probe.center_of_mass();
  return r;
}

TEST(WholeBodyQpTest, ClosedLoopStandsTenSecondsOnThePlant) {
  const World w("flat_ground");
  Eigen::Vector3d target = Eigen::Vector3d::Zero();
  const LoopResult r = run_closed_loop(w, 10.0, [&](double, const Eigen::Vector3d& com0) {
    target = com0;
    return com0;
  });
  EXPECT_EQ(r.failures, 0);
  EXPECT_LT(r.max_height_error, 0.02);
  EXPECT_LT(r.max_tilt, 0.05);
  EXPECT_LT((r.final_com - target).norm(), 0.01);
  std::printf("standing 10 s: max |dz| %.2e m, max tilt %.2e rad, max QP iterations %d\n",
              r.max_height_error, r.max_tilt, r.max_iterations);
}

TEST(WholeBodyQpTest, ClosedLoopShiftsTheComOverTheRightSole) {
  const World w("flat_ground");
  dynamics::SimbodyRobot probe(w.robot);
  {
    plant::PlantSimulation sim(w.robot, w.scene);
    probe.set_state(sim.state().robot);
  }
  const Eigen::Vector3d right = surface_pose(probe, w.robot.surface("RightSole")).translation();
  Eigen::Vector3d goal = Eigen::Vector3d::Zero();
  // Smoothstep from the initial CoM to the point above the right sole's centre over 2 s.
  const LoopResult r = run_closed_loop(w, 4.0, [&](double t, const Eigen::Vector3d& com0) {
    goal = Eigen::Vector3d(right.x(), right.y(), com0.z());
    return Eigen::Vector3d(com0 + smoothstep(t / 2.0) * (goal - com0));
  });
  EXPECT_EQ(r.failures, 0);
  EXPECT_LT((r.final_com - goal).head<2>().norm(), 0.02)
      << "final CoM " << r.final_com.transpose() << " goal " << goal.transpose();
  EXPECT_LT(r.max_height_error, 0.02);
  EXPECT_LT(r.max_tilt, 0.05);
  std::printf("CoM shift: final horizontal error %.4f m (shift %.3f m), max QP iterations %d\n",
              (r.final_com - goal).head<2>().norm(), std::abs(right.y()), r.max_iterations);
}

// CoM over the right sole (2 s), then the left sole leaves the constraint set and tracks a target
// 5 cm above its start (1.5 s): the moving-link task in closed loop, in single support.
TEST(WholeBodyQpTest, ClosedLoopLiftsTheLeftFootInSingleSupport) {
  const World w("flat_ground");
  plant::PlantSimulation sim(w.robot, w.scene);
  WholeBodyQp wbc(w.robot, w.scene);
  WholeBodyQpOutput out = wbc.make_output();
  dynamics::SimbodyRobot probe(w.robot);
  probe.set_state(sim.state().robot);
  FsmOutput targets = standing_targets(w, probe);
  const int left = w.robot_surface("LeftSole");
  const Eigen::Vector3d com0 = probe.center_of_mass();
  const Eigen::Vector3d right = surface_pose(probe, w.robot.surface("RightSole")).translation();
  const Eigen::Vector3d goal(right.x(), right.y(), com0.z());
  const Eigen::Isometry3d left0 = surface_pose(probe, w.robot.surface("LeftSole"));
  const Eigen::Vector3d lift = left0.translation() + Eigen::Vector3d(0.0, 0.0, 0.05);
  int failures = 0;
  double max_tilt = 0.0;
  for (int k = 0; k < 4000; ++k) {
    const double t = sim.state().time;
    targets.com_target = com0 + smoothstep(t / 2.0) * (goal - com0);
    if (k == 2500) release_contact(targets, left, Eigen::Quaterniond(left0.linear()));
    if (k >= 2500) {
      targets.moving_target_position =
          left0.translation() + smoothstep(t - 2.5) * (lift - left0.translation());
    }
    wbc.update(sim.state().robot, targets, out);
    if (out.status != WbcStatus::kOk) ++failures;
    sim.step(out.torque);
    const Eigen::Vector3d up = sim.state().robot.base_orientation * Eigen::Vector3d::UnitZ();
    max_tilt = std::max(max_tilt, std::acos(std::clamp(up.z(), -1.0, 1.0)));
  }
  probe.set_state(sim.state().robot);
  const Eigen::Vector3d foot = surface_pose(probe, w.robot.surface("LeftSole")).translation();
  EXPECT_EQ(failures, 0);
  EXPECT_LT((foot - lift).norm(), 0.01) << "left sole " << foot.transpose();
  EXPECT_LT((probe.center_of_mass() - goal).head<2>().norm(), 0.02);
  EXPECT_LT(max_tilt, 0.05);
  for (const plant::SurfaceContactState& c : sim.state().contacts) {
    if (c.name == "LeftSole") {
      EXPECT_FALSE(c.in_contact);
    }
    if (c.name == "RightSole") {
      EXPECT_TRUE(c.in_contact);
    }
  }
  std::printf("foot lift: sole error %.4f m, CoM error %.4f m, max tilt %.4f rad\n",
              (foot - lift).norm(), (probe.center_of_mass() - goal).head<2>().norm(), max_tilt);
}

// After the lift, the left sole is driven to a target inside the right leg: with the
// self-collision dampers the legs' shapes stay apart, without them they collide. The distance is
// measured by a separate damper set on a probe model of the plant's state.
double min_leg_distance_driving_the_left_foot_into_the_right_leg(bool avoidance) {
  const World w("flat_ground");
  plant::PlantSimulation sim(w.robot, w.scene);
  WholeBodyQpConfig config;
  config.self_collision_avoidance = avoidance;
  WholeBodyQp wbc(w.robot, w.scene, config);
  WholeBodyQpOutput out = wbc.make_output();
  dynamics::SimbodyRobot probe(w.robot);
  probe.set_state(sim.state().robot);
  SelfCollisionDampers meter(w.robot, probe);
  Eigen::MatrixXd C(meter.num_shape_pairs(), probe.num_velocities());
  Eigen::VectorXd lower(meter.num_shape_pairs());
  Eigen::VectorXd nu(probe.num_velocities());
  FsmOutput targets = standing_targets(w, probe);
  const int left = w.robot_surface("LeftSole");
  const Eigen::Vector3d com0 = probe.center_of_mass();
  const Eigen::Vector3d right = surface_pose(probe, w.robot.surface("RightSole")).translation();
  const Eigen::Vector3d goal(right.x(), right.y(), com0.z());
  const Eigen::Isometry3d left0 = surface_pose(probe, w.robot.surface("LeftSole"));
  const Eigen::Vector3d lift = left0.translation() + Eigen::Vector3d(0.0, 0.0, 0.05);
  const Eigen::Vector3d inside(right.x(), right.y() + 0.04, lift.z());
  double min_distance = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 5000; ++k) {
    const double t = sim.state().time;
    targets.com_target = com0 + smoothstep(t / 2.0) * (goal - com0);
    if (k == 2500) release_contact(targets, left, Eigen::Quaterniond(left0.linear()));
    if (k >= 2500) {
      targets.moving_target_position = left0.translation() +
                                       smoothstep(t - 2.5) * (lift - left0.translation()) +
                                       smoothstep(t - 3.5) * (inside - lift);
    }
    wbc.update(sim.state().robot, targets, out);
    sim.step(out.torque);
    if (k >= 2500) {
      probe.set_state(sim.state().robot);
      sim.state().robot.generalized_velocity(nu);
      meter.assemble(probe, nu, 1e-3, C, lower);
      min_distance = std::min(min_distance, meter.min_distance());
    }
  }
  return min_distance;
}

TEST(WholeBodyQpTest, SelfCollisionDampersKeepTheLegsApart) {
  const double with = min_leg_distance_driving_the_left_foot_into_the_right_leg(true);
  const double without = min_leg_distance_driving_the_left_foot_into_the_right_leg(false);
  std::printf("min leg shape distance: %.4f m with dampers, %.4f m without\n", with, without);
  EXPECT_GT(with, 0.5 * SelfCollisionConfig{}.safety_distance);
  EXPECT_LE(without, 0.0);
}

TEST(WholeBodyQpTest, BadInputHoldsTheLastTorqueWithoutThrowing) {
  const World w("flat_ground");
  WholeBodyQp wbc(w.robot, w.scene);
  WholeBodyQpOutput out = wbc.make_output();
  const dynamics::FloatingBaseState good = w.initial_state();
  dynamics::SimbodyRobot ref(w.robot);
  ref.set_state(good);
  const FsmOutput targets = standing_targets(w, ref);
  wbc.update(good, targets, out);
  ASSERT_EQ(out.status, WbcStatus::kOk);
  EXPECT_FALSE(out.holding);
  const Eigen::VectorXd valid = out.torque;

  dynamics::FloatingBaseState bad = good;
  bad.joint_positions[3] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NO_THROW(wbc.update(bad, targets, out));
  EXPECT_EQ(out.status, WbcStatus::kInvalidState);
  EXPECT_TRUE(out.holding);
  EXPECT_EQ(out.torque, valid);

  bad = good;
  bad.base_angular_velocity.x() = std::numeric_limits<double>::infinity();
  EXPECT_NO_THROW(wbc.update(bad, targets, out));
  EXPECT_EQ(out.status, WbcStatus::kInvalidState);

  bad = good;
  bad.joint_velocities.resize(3);
  EXPECT_NO_THROW(wbc.update(bad, targets, out));
  EXPECT_EQ(out.status, WbcStatus::kInvalidState);

  FsmOutput bad_targets = targets;
  bad_targets.com_target.y() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NO_THROW(wbc.update(good, bad_targets, out));
  EXPECT_EQ(out.status, WbcStatus::kInvalidTarget);
  EXPECT_EQ(out.torque, valid);

  bad_targets = targets;
  bad_targets.active_contacts[0].scene_surface = 99;
  EXPECT_NO_THROW(wbc.update(good, bad_targets, out));
  EXPECT_EQ(out.status, WbcStatus::kInvalidTarget);

  // Back to valid input: the controller recovers.
  wbc.update(good, targets, out);
  EXPECT_EQ(out.status, WbcStatus::kOk);
  EXPECT_FALSE(out.holding);
}

TEST(WholeBodyQpTest, BadConfigurationIsAnErrorNamingTheField) {
  const World w("flat_ground");
  WholeBodyQpConfig config;
  config.friction_margin = 1.5;
  try {
    WholeBodyQp wbc(w.robot, w.scene, config);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("friction_margin"));
  }
  config = {};
  config.force_regularization = 0.0;
  EXPECT_THROW(WholeBodyQp(w.robot, w.scene, config), std::invalid_argument);
}

}  // namespace
}  // namespace mindstep::controller
