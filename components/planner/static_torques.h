#pragma once
// Joint torques that hold the robot still under gravity and given contact forces:
// tau = g(q) - sum_c J_c(q)^T f_c, computed by summing external wrenches over each joint's subtree
// (no Jacobian is formed).

#include <Eigen/Geometry>
#include <vector>

#include "robot/kinematics.h"
#include "robot/robot_model.h"

namespace mindstep::planner {

/// A force applied by the environment on a robot link at a point.
struct PointForce {
  std::size_t link = 0;                             ///< index in KinematicTree::link_names()
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  ///< application point, world, m
  Eigen::Vector3d force = Eigen::Vector3d::Zero();  ///< world, N
};

/// Static joint torques of a floating-base robot. Constant model data plus a preallocated
/// workspace: one instance per thread.
class StaticTorques {
 public:
  /// `tree` must be built from `model` and outlive this object. gravity: world, m/s².
  StaticTorques(const robot::RobotModel& model, const robot::KinematicTree& tree,
                const Eigen::Vector3d& gravity = Eigen::Vector3d(0.0, 0.0, -9.81));

  /// Actuator torques (N·m or N, actuated_joints order) for static equilibrium: the torque each
  /// joint must exert on its child subtree to cancel the moment of gravity and of `forces` on that
  /// subtree about the joint axis, i.e. tau = dV/dq - J^T f. Mimic joints add their share to the
  /// joint they follow (times the multiplier). Poses from KinematicTree::forward().
  /// Planner inner loop: no allocation. Throws std::invalid_argument on wrong sizes (both given).
  void compute(const std::vector<Eigen::Isometry3d>& world_from_link,
               const std::vector<PointForce>& forces, Eigen::Ref<Eigen::VectorXd> tau) const;

 private:
  struct Joint {
    std::size_t child = 0;  // link index
    bool prismatic = false;
    Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  // in the child (= joint) frame
    std::size_t q_index = 0;
    double multiplier = 1.0;
  };
  const robot::KinematicTree& tree_;
  Eigen::Vector3d gravity_;
  std::vector<int> parent_;  // per link, -1 for the root
  std::vector<Joint> joints_;
  // Workspace: per-link subtree force and moment about the world origin.
  mutable std::vector<Eigen::Vector3d> force_, moment_;
};

}  // namespace mindstep::planner
