// The plant simulation core: energy conservation, standing, dropping, torque handling,
// determinism, JVRC-1, and configuration errors.

#include "plant/plant_simulation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "plant_fixtures.h"
#include "support/shared_data.h"

namespace mindstep::plant {
namespace {

using test::StandingController;

double normal_force_sum(const PlantState& s) {
  double f = 0.0;
  for (const SurfaceContactState& c : s.contacts) f += c.force.z();
  return f;
}

std::vector<std::string> soles(const robot::RobotModel& m) {
  std::vector<std::string> out;
  for (const robot::ContactSurface& s : m.surfaces) {
    if (s.name.find("Sole") != std::string::npos) out.push_back(s.name);
  }
  return out;
}

struct EnergyRun {
  double max_error = 0.0;    // max |E - E0|, J
  double ke0 = 0.0;          // initial kinetic energy, J
  double max_speed_z = 0.0;  // max |base vertical speed|, m/s
  double mass = 0.0;
};

// A free-floating, undamped, unlimited robot coasting for `duration` with zero torque.
EnergyRun energy_drift(const robot::RobotModel& model, const Eigen::Vector3d& gravity, double h,
                       double duration) {
  PlantConfig config;
  config.time_step = h;
  config.robot.gravity = gravity;
  config.robot.joint_dynamics = false;
  config.robot.joint_limits = false;
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.translation().z() = 1.0;
  PlantSimulation sim(model, test::empty_scene(base, model.half_sitting), config);
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> vel(-0.5, 0.5);
  dynamics::FloatingBaseState s = sim.initial_state();
  for (int j = 0; j < s.joint_velocities.size(); ++j) s.joint_velocities[j] = vel(rng);
  s.base_angular_velocity = Eigen::Vector3d(vel(rng), vel(rng), vel(rng));
  s.base_linear_velocity = Eigen::Vector3d(vel(rng), vel(rng), 2.0);
  sim.set_robot_state(s);
  EnergyRun run;
  run.mass = sim.robot().total_mass();
  run.ke0 = sim.robot().kinetic_energy();
  const double e0 = run.ke0 + sim.robot().potential_energy();
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(sim.robot().num_joints());
  const int steps = static_cast<int>(std::lround(duration / h));
  for (int k = 0; k < steps; ++k) {
    EXPECT_EQ(sim.step(zero), StepStatus::Ok);
    const double e = sim.robot().kinetic_energy() + sim.robot().potential_energy();
    run.max_error = std::max(run.max_error, std::abs(e - e0));
    run.max_speed_z =
        std::max(run.max_speed_z, std::abs(sim.state().robot.base_linear_velocity.z()));
  }
  return run;
}

// Semi-explicit Euler is first order and symplectic: the energy error stays bounded (no drift)
// at O(h). Two parts: the internal motion, about h * (fastest link rate, a few rad/s) relative to
// the kinetic energy, i.e. < 5e-3 of KE0 at h = 1 ms; and, under gravity, the scheme's modified
// energy in free fall, which differs from the true one by m*g*h*|v_z|/2. Halving h must halve the
// error (first-order convergence), which a wrong force or mapping would not do.
TEST(PlantSimulationTest, EnergyIsConservedFreeFloatingWithAndWithoutGravity) {
  const robot::RobotModel model = test::hrp2_model();
  for (const Eigen::Vector3d& g : {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0, 0, -9.81)}) {
    const EnergyRun r1 = energy_drift(model, g, 1e-3, 1.0);
    const EnergyRun r2 = energy_drift(model, g, 0.5e-3, 1.0);
    const double bound = 5e-3 * r1.ke0 + 0.5 * r1.mass * g.norm() * 1e-3 * r1.max_speed_z;
    EXPECT_LT(r1.max_error, bound) << "g = " << g.z();
    EXPECT_GT(r1.max_error, 0.0);
    const double ratio = r2.max_error / r1.max_error;
    EXPECT_GT(ratio, 0.35) << "first-order convergence expected, g = " << g.z();
    EXPECT_LT(ratio, 0.65) << "first-order convergence expected, g = " << g.z();
  }
}

// Runs the standing controller on a plant; returns the max base displacement from the start.
struct StandResult {
  double max_base_drift = 0.0;
  double max_tilt = 0.0;  // rad
  double max_penetration = 0.0;
  double final_normal = 0.0;  // N, mean over the last 0.5 s
  double final_speed = 0.0;   // |nu| at the end
  bool all_ok = true;
};

StandResult stand(PlantSimulation& sim, const Eigen::VectorXd& posture, double seconds) {
  StandingController ctrl(sim.robot(), posture, soles(sim.robot().model()));
  StandResult r;
  const Eigen::Vector3d p0 = sim.state().robot.base_position;
  const int steps = static_cast<int>(std::lround(seconds / sim.config().time_step));
  const int tail = static_cast<int>(std::lround(0.5 / sim.config().time_step));
  for (int k = 0; k < steps; ++k) {
    const StepStatus st = sim.step(ctrl.torque(sim.state()));
    r.all_ok = r.all_ok && (st == StepStatus::Ok || st == StepStatus::TorqueSaturated);
    const PlantState& s = sim.state();
    r.max_base_drift = std::max(r.max_base_drift, (s.robot.base_position - p0).norm());
    const Eigen::Vector3d up = s.robot.base_orientation * Eigen::Vector3d::UnitZ();
    r.max_tilt = std::max(r.max_tilt, std::acos(std::clamp(up.z(), -1.0, 1.0)));
    for (const SurfaceContactState& c : s.contacts) {
      r.max_penetration = std::max(r.max_penetration, c.max_penetration);
    }
    if (k >= steps - tail) r.final_normal += normal_force_sum(s) / tail;
  }
  const PlantState& s = sim.state();
  r.final_speed = std::sqrt(s.robot.base_linear_velocity.squaredNorm() +
                            s.robot.base_angular_velocity.squaredNorm() +
                            s.robot.joint_velocities.squaredNorm());
  return r;
}

TEST(PlantSimulationTest, Hrp2StandsInHalfSittingForTenSeconds) {
  const robot::RobotModel model = test::hrp2_model();
  PlantSimulation sim(model, test::hrp2_scene(model, "flat_ground"));
  const double weight = sim.robot().total_mass() * 9.81;
  // Settled placement: the weight is carried from the first step.
  EXPECT_NEAR(normal_force_sum(sim.state()), weight, 0.05 * weight);
  const StandResult r = stand(sim, model.half_sitting_vector(), 10.0);
  EXPECT_TRUE(r.all_ok);
  EXPECT_LT(r.max_base_drift, 0.01);
  EXPECT_LT(r.max_tilt, 0.02);
  EXPECT_NEAR(r.final_normal, weight, 0.01 * weight);
  EXPECT_LT(r.final_speed, 1e-3);
  for (const SurfaceContactState& c : sim.state().contacts) {
    if (c.name.find("Sole") != std::string::npos) {
      EXPECT_TRUE(c.in_contact) << c.name;
    } else {
      EXPECT_FALSE(c.in_contact) << c.name;
    }
  }
  EXPECT_NEAR(sim.state().time, 10.0, 1e-9);
  EXPECT_EQ(sim.state().step, 10000u);
}

// From 2 cm the soles hit at 0.63 m/s; the 60-kg robot's 11.4 J must be absorbed by the contact
// and the legs. With the default Hunt–Crossley stiffness (a sole sinks 1.5 mm under the whole
// weight) the impact peak stays well under 6 mm.
TEST(PlantSimulationTest, Hrp2DroppedFromTwoCentimetresSettlesOnItsSoles) {
  const robot::RobotModel model = test::hrp2_model();
  PlantConfig config;
  config.initial_height_offset = 0.02;
  PlantSimulation sim(model, test::hrp2_scene(model, "flat_ground"), config);
  EXPECT_NEAR(normal_force_sum(sim.state()), 0.0, 1e-12);
  const StandResult r = stand(sim, model.half_sitting_vector(), 6.0);
  EXPECT_TRUE(r.all_ok);
  EXPECT_LT(r.max_penetration, 0.006);
  EXPECT_LT(r.max_tilt, 0.05);
  const double weight = sim.robot().total_mass() * 9.81;
  EXPECT_NEAR(r.final_normal, weight, 0.01 * weight);
  EXPECT_LT(sim.state().robot.base_linear_velocity.norm(), 5e-3);
  for (const SurfaceContactState& c : sim.state().contacts) {
    if (c.name.find("Sole") != std::string::npos) {
      EXPECT_TRUE(c.in_contact) << c.name;
    }
  }
}

TEST(PlantSimulationTest, TorquesAreSaturatedAndNonFiniteTorquesRejected) {
  const robot::RobotModel model = test::hrp2_model();
  PlantSimulation sim(model, test::hrp2_scene(model, "flat_ground"));
  const int n = sim.robot().num_joints();
  const Eigen::VectorXd& limit = sim.robot().effort_limits();
  Eigen::VectorXd tau = Eigen::VectorXd::Constant(n, 1.0);
  EXPECT_EQ(sim.step(tau), StepStatus::Ok);
  EXPECT_EQ(sim.state().applied_torques, tau);
  tau[3] = 10.0 * limit[3];
  tau[5] = -10.0 * limit[5];
  EXPECT_EQ(sim.step(tau), StepStatus::TorqueSaturated);
  EXPECT_EQ(sim.state().applied_torques[3], limit[3]);
  EXPECT_EQ(sim.state().applied_torques[5], -limit[5]);
  const Eigen::VectorXd held = sim.state().applied_torques;
  Eigen::VectorXd bad = Eigen::VectorXd::Zero(n);
  bad[0] = std::nan("");
  EXPECT_EQ(sim.step(bad), StepStatus::TorqueRejected);
  EXPECT_EQ(sim.state().applied_torques, held);
  EXPECT_EQ(sim.state().last_status, StepStatus::TorqueRejected);
  bad[0] = INFINITY;
  EXPECT_EQ(sim.step(bad), StepStatus::TorqueRejected);
  EXPECT_EQ(sim.state().step, 4u);
  EXPECT_TRUE(sim.state().robot.joint_positions.allFinite());
  EXPECT_THROW(sim.step(Eigen::VectorXd::Zero(n - 1)), std::invalid_argument);
}

TEST(PlantSimulationTest, RunsAreBitIdenticalAndResetRestartsThem) {
  const robot::RobotModel model = test::hrp2_model();
  const robot::Scene scene = test::hrp2_scene(model, "flat_ground");
  PlantSimulation a(model, scene), b(model, scene);
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 5.0);
  std::vector<Eigen::VectorXd> inputs;
  for (int k = 0; k < 300; ++k) {
    Eigen::VectorXd t(a.robot().num_joints());
    for (int j = 0; j < t.size(); ++j) t[j] = noise(rng);
    inputs.push_back(t);
  }
  StandingController ca(a.robot(), model.half_sitting_vector(), soles(model));
  StandingController cb(b.robot(), model.half_sitting_vector(), soles(model));
  for (const Eigen::VectorXd& t : inputs) {
    a.step(ca.torque(a.state()) + t);
    b.step(cb.torque(b.state()) + t);
  }
  EXPECT_EQ(a.state().robot.joint_positions, b.state().robot.joint_positions);
  EXPECT_EQ(a.state().robot.base_position, b.state().robot.base_position);
  EXPECT_EQ(a.state().contacts[0].force, b.state().contacts[0].force);
  const Eigen::VectorXd q_end = a.state().robot.joint_positions;
  a.reset();
  EXPECT_EQ(a.state().step, 0u);
  EXPECT_EQ(a.state().time, 0.0);
  EXPECT_EQ(a.state().robot.joint_positions, a.initial_state().joint_positions);
  StandingController ca2(a.robot(), model.half_sitting_vector(), soles(model));
  for (const Eigen::VectorXd& t : inputs) a.step(ca2.torque(a.state()) + t);
  EXPECT_EQ(a.state().robot.joint_positions, q_end);
}

TEST(PlantSimulationTest, Jvrc1LoadsAndStands) {
  const auto model = test::jvrc1_model();
  if (!model) GTEST_SKIP() << "shared data missing: models/jvrc1 (set MINDSTEP_SHARED_DIR)";
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.translation() = Eigen::Vector3d(0, 0, 0.85);
  PlantSimulation sim(*model,
                      test::flat_scene(base, test::jvrc1_posture(), {"LeftSole", "RightSole"}));
  Eigen::VectorXd posture = Eigen::VectorXd::Zero(sim.robot().num_joints());
  for (const auto& [j, v] : test::jvrc1_posture()) posture[model->actuated_index(j)] = v;
  const StandResult r = stand(sim, posture, 3.0);
  EXPECT_TRUE(r.all_ok);
  // The test's joint PD holds JVRC-1's 1.5-kg feet with small ankle gains, so the body sways
  // slowly (~1.4 s period, a few cm) over its feet instead of standing rigidly; it must not fall.
  EXPECT_LT(r.max_base_drift, 0.05);
  EXPECT_LT(r.max_tilt, 0.08);
  const double weight = 62.4 * 9.81;
  EXPECT_NEAR(r.final_normal, weight, 0.01 * weight);
}

TEST(PlantSimulationTest, BadSceneOrConfigurationIsAnErrorNamingIt) {
  const robot::RobotModel model = test::hrp2_model();
  robot::Scene scene = test::hrp2_scene(model, "flat_ground");
  const auto message = [&](const robot::Scene& sc, const PlantConfig& cfg) {
    try {
      PlantSimulation sim(model, sc, cfg);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  robot::Scene bad_joint = scene;
  bad_joint.posture["NO_SUCH_JOINT"] = 0.1;
  EXPECT_NE(message(bad_joint, {}).find("NO_SUCH_JOINT"), std::string::npos);
  robot::Scene bad_surface = scene;
  bad_surface.initial_contacts.push_back({"NoSuchSole", "floor_top"});
  EXPECT_NE(message(bad_surface, {}).find("NoSuchSole"), std::string::npos);
  robot::Scene bad_body = scene;
  bad_body.bodies[0].half_extents.z() = 0.0;
  EXPECT_NE(message(bad_body, {}).find("floor"), std::string::npos);
  PlantConfig bad_step;
  bad_step.time_step = -1e-3;
  EXPECT_NE(message(scene, bad_step).find("time_step"), std::string::npos);
  PlantConfig bad_grid;
  bad_grid.contact.grid_x = 1;
  EXPECT_NE(message(scene, bad_grid).find("grid_x"), std::string::npos);
  PlantConfig bad_stiffness;
  bad_stiffness.contact.stiffness = 0.0;
  EXPECT_NE(message(scene, bad_stiffness).find("stiffness"), std::string::npos);
}

}  // namespace
}  // namespace mindstep::plant
