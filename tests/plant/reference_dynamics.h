#pragma once
// An independent rigid-body dynamics implementation for the tests: recursive Newton–Euler over the
// URDF link tree of a RobotModel, in the world frame, every URDF link a separate body (nothing is
// merged), mimic joints expanded by hand. Shares no code with the Simbody model builder.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "dynamics/floating_base_state.h"
#include "robot/robot_model.h"

namespace mindstep::plant::test {

class ReferenceDynamics {
 public:
  /// lock_mimic: mimic joints stay at q = offset (MimicMode::Lock); otherwise they follow.
  explicit ReferenceDynamics(const robot::RobotModel& model, bool lock_mimic = false);

  /// Generalized forces M nudot + h for a wire-order state and acceleration (6 + n), with the
  /// gravity vector g (world, m/s²).
  Eigen::VectorXd inverse_dynamics(const dynamics::FloatingBaseState& state,
                                   const Eigen::VectorXd& nudot,
                                   const Eigen::Vector3d& gravity) const;
  /// Mass matrix by columns of inverse dynamics at zero velocity and zero gravity.
  Eigen::MatrixXd mass_matrix(const dynamics::FloatingBaseState& state) const;
  /// World poses of every link (URDF names in `link_names()` order).
  std::vector<Eigen::Isometry3d> link_poses(const dynamics::FloatingBaseState& state) const;
  /// Whole-body CoM, world.
  Eigen::Vector3d center_of_mass(const dynamics::FloatingBaseState& state) const;
  const std::vector<std::string>& link_names() const { return names_; }
  double total_mass() const;

 private:
  struct Link {
    int parent = -1;
    const robot::JointInfo* joint = nullptr;
    int actuated = -1;        // index of the joint (or of its master when mimic)
    double multiplier = 1.0;  // mimic
    double offset = 0.0;
    bool moving = false;
    double mass = 0.0;
    Eigen::Vector3d com = Eigen::Vector3d::Zero();      // link frame
    Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  // about the com, link frame axes
  };
  struct Kinematics {
    std::vector<Eigen::Matrix3d> R;
    std::vector<Eigen::Vector3d> o;
  };
  Kinematics forward(const dynamics::FloatingBaseState& state) const;

  std::vector<Link> links_;  // topological order, root first
  std::vector<std::string> names_;
  int n_ = 0;
};

}  // namespace mindstep::plant::test
