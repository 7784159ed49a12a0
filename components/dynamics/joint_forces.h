#pragma once
// Passive joint forces of the Simbody robot: URDF <dynamics> damping and Coulomb friction, and
// position limits as stiff one-sided spring-dampers.

#include <utility>
#include <vector>

#include "dynamics/simbody.h"

namespace mindstep::dynamics {

/// Passive behaviour of one single-DOF joint (revolute, continuous or prismatic).
/// Units: N·m and rad for revolute joints, N and m for prismatic ones.
struct JointPassiveParameters {
  SimTK::QIndex q;                  ///< Simbody coordinate of the joint.
  SimTK::UIndex u;                  ///< Simbody generalized speed of the joint.
  double damping = 0.0;             ///< Viscous damping, N·m·s/rad (URDF <dynamics damping>).
  double friction = 0.0;            ///< Coulomb friction torque, N·m (URDF <dynamics friction>).
  double friction_velocity = 0.01;  ///< Velocity at which friction reaches 76 % (tanh(1)), rad/s.
  bool limited = false;             ///< false for continuous joints or when limits are disabled.
  double lower = 0.0;               ///< Lower position limit, rad.
  double upper = 0.0;               ///< Upper position limit, rad.
  double limit_stiffness = 0.0;     ///< Stop stiffness beyond a limit, N·m/rad.
  double limit_damping = 0.0;       ///< Stop damping while beyond a limit, N·m·s/rad.
};

/// Simbody force element applying, for every listed joint:
///   tau = -damping*qdot - friction*tanh(qdot/friction_velocity) + tau_stop
/// where tau_stop = k*(lower - q) - d*qdot beyond the lower limit (and symmetrically beyond the
/// upper one), clipped so that the stop only pushes back into the range (it never pulls, which
/// would make the joint stick to its limit). The spring part is conservative and reported as
/// potential energy; damping, friction and the stop damping dissipate.
///
/// Why a penalty stop and not a Simbody constraint: a unilateral constraint needs an event-driven
/// or impulse time stepper; a stiff spring works with the fixed-step semi-explicit Euler used by
/// the plant as long as h*omega stays well below 2, which SimbodyRobot guarantees per joint when it
/// chooses the stiffness (see SimbodyRobotOptions).
class JointForcesImpl : public SimTK::Force::Custom::Implementation {
 public:
  explicit JointForcesImpl(std::vector<JointPassiveParameters> joints);

  void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                 SimTK::Vector_<SimTK::Vec3>& particle_forces,
                 SimTK::Vector& mobility_forces) const override;
  SimTK::Real calcPotentialEnergy(const SimTK::State& state) const override;

  const std::vector<JointPassiveParameters>& joints() const { return joints_; }
  /// Replaces the joint list (only before any State of the system is realized to Dynamics).
  void set_joints(std::vector<JointPassiveParameters> joints) { joints_ = std::move(joints); }

 private:
  std::vector<JointPassiveParameters> joints_;
};

}  // namespace mindstep::dynamics
