#pragma once
// The robot state in the wire convention shared by plant, controller and viewers.

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace mindstep::dynamics {

/// Configuration and velocity of a floating-base robot, in the convention of the robot-state topic.
///
/// Generalized velocity order used by every query of SimbodyRobot ("wire order", size 6 + n):
///   nu = [base linear velocity (3), base angular velocity (3), joint velocities (n)]
/// with both base velocities in the world frame, the linear one being the velocity of the base
/// link's origin. Joints are in RobotModel::actuated_joints order.
struct FloatingBaseState {
  /// Base link origin in the world frame, m.
  Eigen::Vector3d base_position = Eigen::Vector3d::Zero();
  /// Orientation of the base link, base → world (coefficients w, x, y, z on the wire).
  Eigen::Quaterniond base_orientation = Eigen::Quaterniond::Identity();
  /// Velocity of the base link origin, world frame, m/s.
  Eigen::Vector3d base_linear_velocity = Eigen::Vector3d::Zero();
  /// Angular velocity of the base link, world frame, rad/s.
  Eigen::Vector3d base_angular_velocity = Eigen::Vector3d::Zero();
  /// Joint positions, rad (m for prismatic joints), actuated_joints order.
  Eigen::VectorXd joint_positions;
  /// Joint velocities, rad/s (m/s), actuated_joints order.
  Eigen::VectorXd joint_velocities;

  /// A state at rest at the origin with n joints at zero.
  static FloatingBaseState zero(Eigen::Index n) {
    FloatingBaseState s;
    s.joint_positions = Eigen::VectorXd::Zero(n);
    s.joint_velocities = Eigen::VectorXd::Zero(n);
    return s;
  }

  /// Writes nu (wire order, size 6 + n) into `nu`; `nu` must already have that size.
  void generalized_velocity(Eigen::Ref<Eigen::VectorXd> nu) const {
    nu.head<3>() = base_linear_velocity;
    nu.segment<3>(3) = base_angular_velocity;
    nu.tail(joint_velocities.size()) = joint_velocities;
  }

  /// Reads the velocities from nu (wire order, size 6 + n).
  void set_generalized_velocity(const Eigen::Ref<const Eigen::VectorXd>& nu) {
    base_linear_velocity = nu.head<3>();
    base_angular_velocity = nu.segment<3>(3);
    joint_velocities = nu.tail(nu.size() - 6);
  }
};

}  // namespace mindstep::dynamics
