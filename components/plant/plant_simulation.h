#pragma once
// The plant simulation core: the Simbody robot standing in a scene of fixed boxes, compliant
// contact, advanced by exactly one fixed step per call. DDS-free; the plant node wraps it.

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "dynamics/floating_base_state.h"
#include "dynamics/simbody_robot.h"
#include "plant/contact_config.h"
#include "plant/external_push.h"
#include "robot/robot_model.h"
#include "robot/scene.h"

namespace mindstep::plant {

class ContactModel;       // plant/contact_model.h
struct ContactResult;     // plant/contact_model.h
class ExternalPushForce;  // plant/external_push_force.h

/// Plant configuration (plain data; the lead maps YAML onto it). Validated at construction.
struct PlantConfig {
  /// Integration step, s. The plant runs at 1 kHz; the contact and joint-stop stiffnesses are
  /// stable at this step (see ContactConfig, SimbodyRobotOptions).
  double time_step = 1e-3;
  /// Model options; its time_step is overwritten with the one above.
  dynamics::SimbodyRobotOptions robot;
  ContactConfig contact;
  /// Place the robot so that its initial-contact surfaces sink by their static share of the
  /// weight (the robot starts settled instead of dropping or popping out of the floor).
  bool settle_initial_contacts = true;
  /// Added to the base height after placement, m (e.g. 0.02 for a drop test).
  double initial_height_offset = 0.0;
  /// External pushes (time since reset; see ExternalPush). Validated against the robot's links.
  std::vector<ExternalPush> pushes;
};

/// Result of one step.
enum class StepStatus {
  Ok,
  /// At least one torque exceeded its effort limit and was clipped.
  TorqueSaturated,
  /// The torque vector had a NaN or infinite entry: it was rejected and the last valid torque
  /// was applied instead.
  TorqueRejected,
  /// The state became non-finite; it was rolled back to the previous step. reset() to go on.
  Diverged,
};

const char* to_string(StepStatus status);

/// What the scene applies on one robot contact surface.
struct SurfaceContactState {
  std::string name;
  Eigen::Vector3d force = Eigen::Vector3d::Zero();   ///< N, world frame
  Eigen::Vector3d torque = Eigen::Vector3d::Zero();  ///< N·m about the surface origin, world
  bool in_contact = false;
  double max_penetration = 0.0;  ///< m
};

/// The published state.
struct PlantState {
  double time = 0.0;       ///< simulated time, s (step * time_step)
  std::uint64_t step = 0;  ///< steps since reset
  dynamics::FloatingBaseState robot;
  /// Torques applied during the last step (after saturation / rejection), N·m, actuated order.
  Eigen::VectorXd applied_torques;
  std::vector<SurfaceContactState> contacts;  ///< RobotModel::surfaces order
  StepStatus last_status = StepStatus::Ok;
  /// Sum of the external push forces applied during the last step, N, world (zero after reset).
  Eigen::Vector3d push_force = Eigen::Vector3d::Zero();
};

/// Fixed-step simulation of a robot in a scene.
///
/// Integrator: semi-explicit (symplectic) Euler with the state's own accelerations,
///   u1 = u0 + h udot(q0, u0),   q1 = q0 + h N(q0) u1,
/// the scheme of SimTK::SemiExplicitEulerIntegrator, written out here so that the friction anchors
/// (a discrete state) advance exactly once per step and the force evaluation at (q1, u1) serves
/// both the published contact wrench and the next step. One force + articulated-body evaluation
/// per step; symplectic (energy errors stay bounded instead of drifting as with explicit Euler),
/// and stable with the contact and joint-stop stiffnesses as long as h·omega < 2 for their modes,
/// which the defaults keep below ~1. A higher-order RK step would cost 4 evaluations for accuracy
/// the contact model does not have.
class PlantSimulation {
 public:
  /// Throws std::invalid_argument naming the element for a bad model, scene or configuration
  /// (unknown joint in the posture, unknown initial-contact surface, bad step, ...).
  PlantSimulation(const robot::RobotModel& robot, const robot::Scene& scene,
                  const PlantConfig& config = {});
  ~PlantSimulation();
  PlantSimulation(const PlantSimulation&) = delete;
  PlantSimulation& operator=(const PlantSimulation&) = delete;
  // This header does not include Simbody: ContactModel, ContactResult and ExternalPushForce are
  // declared only (plant/contact_model.h and plant/external_push_force.h define them).

  /// Back to the initial state of the scene (time 0, zero velocity, zero torque held).
  void reset();
  /// Advances exactly one time step with joint torques tau (N·m, actuated order), saturated at
  /// the effort limits. A non-finite tau is rejected (the previous valid torque is held).
  /// Throws std::invalid_argument if tau has the wrong size.
  /// Called at 1 kHz: no allocation, no blocking.
  StepStatus step(const Eigen::VectorXd& tau);
  /// Teleports the robot (zero torque held, friction anchors freed); for tests and tools.
  void set_robot_state(const dynamics::FloatingBaseState& state);
  /// Replaces the push schedule (times since reset, like PlantConfig::pushes); between steps.
  /// Throws std::invalid_argument naming the push and field (an unknown link lists the valid
  /// ones); the previous schedule stays on error. Allocates: not for the 1-kHz path.
  void set_pushes(const std::vector<ExternalPush>& pushes);
  const ExternalPushForce& pushes() const { return *pushes_; }

  const PlantState& state() const { return state_; }
  const dynamics::SimbodyRobot& robot() const { return *robot_; }
  const ContactModel& contact() const { return *contact_; }
  /// The full contact result of the current state (surfaces and link collisions).
  const ContactResult& contact_result() const;
  const PlantConfig& config() const { return config_; }
  /// The initial state used by reset().
  const dynamics::FloatingBaseState& initial_state() const { return initial_; }

 private:
  struct StepVectors;  // the integrator's Simbody vectors (plant_simulation.cc)

  void publish();
  StepStatus roll_back();  // restores the state before the failed step

  PlantConfig config_;
  robot::Scene scene_;
  std::unique_ptr<ContactModel> contact_;      // declared before robot_: outlives the system
  std::unique_ptr<ExternalPushForce> pushes_;  // idem
  std::unique_ptr<dynamics::SimbodyRobot> robot_;
  dynamics::FloatingBaseState initial_;
  PlantState state_;
  Eigen::VectorXd held_torque_;
  std::unique_ptr<StepVectors> vectors_;  // never null
};

}  // namespace mindstep::plant
