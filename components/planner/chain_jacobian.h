#pragma once
// Analytic Jacobians of the posture generator's kinematic quantities with respect to its
// parameters x = (base position t, base rotation vector r, actuated joints q), by walking the
// kinematic chain: a revolute joint with world axis a at o moves a point p by a x (p - o) and
// turns the link by a; a prismatic joint moves it along a. The floating base: dp/dt = I,
// dp/dr = -[p - t]x Jl(r) and the angular velocity is Jl(r) dr, with Jl the left Jacobian of
// SO(3) at r (the base rotation is exp(r)). Replaces finite differences of forward kinematics,
// which cost one tree walk per parameter.

#include <Eigen/Geometry>
#include <vector>

#include "robot/kinematics.h"
#include "robot/robot_model.h"

namespace mindstep::planner {

/// Left Jacobian of SO(3) at rotation vector r: exp(r + d) = exp(Jl(r) d) exp(r) to first order.
Eigen::Matrix3d so3_left_jacobian(const Eigen::Vector3d& r);
/// Its inverse: log(exp(a) exp(r)) = r + Jl(r)^-1 a to first order.
Eigen::Matrix3d so3_left_jacobian_inverse(const Eigen::Vector3d& r);

/// Jacobians (3 x num_params()) on one kinematic tree. One instance per thread (the CoM
/// Jacobian uses a workspace).
class ChainJacobian {
 public:
  /// `tree` must be built from `model` and outlive this object.
  ChainJacobian(const robot::RobotModel& model, const robot::KinematicTree& tree);

  int num_params() const { return 6 + static_cast<int>(tree_.num_actuated()); }

  /// Linear velocity Jacobian of world point `p` fixed to link `link`, for link poses from
  /// KinematicTree::forward() and the base rotation vector `base_r` of x. Overwrites `j`.
  void point(const std::vector<Eigen::Isometry3d>& poses, const Eigen::Vector3d& base_r,
             std::size_t link, const Eigen::Vector3d& p, Eigen::Ref<Eigen::MatrixXd> j) const;
  /// Angular velocity (world) Jacobian of link `link`. Overwrites `j`.
  void angular(const std::vector<Eigen::Isometry3d>& poses, const Eigen::Vector3d& base_r,
               std::size_t link, Eigen::Ref<Eigen::MatrixXd> j) const;
  /// Jacobian of the whole-body centre of mass. Overwrites `j`; allocation-free after the first
  /// call (subtree workspace).
  void com(const std::vector<Eigen::Isometry3d>& poses, const Eigen::Vector3d& base_r,
           Eigen::Ref<Eigen::MatrixXd> j) const;

 private:
  struct Joint {
    bool movable = false;
    bool prismatic = false;
    Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  // in the child link (= joint) frame
    int q_index = -1;
    double multiplier = 1.0;
  };
  const robot::KinematicTree& tree_;
  std::vector<int> parent_;   // per link, -1 for the root
  std::vector<Joint> joint_;  // per link: the joint into it
  mutable std::vector<double> sub_mass_;
  mutable std::vector<Eigen::Vector3d> sub_moment_;  // mass-weighted CoM positions, world
};

}  // namespace mindstep::planner
