#pragma once
// The centre-of-mass task of the whole-body QP (formulation in whole_body_qp.h),
//   c̈ = c̈* = k_p (c* − c) + k_d (ċ* − ċ),
// written on the contact forces: the base translation rows of the equations of motion are the
// total linear momentum balance m c̈ = Σ f + m g, so the task rows are A = Σ_c (force rows of Γ_c)
// s / m on w and its target b = c̈* − g, which needs no J̇_com nu (without any contact c̈ = g
// whatever x is, and the task is absent). ċ is likewise read from the momentum: m ċ = (M nu)_0..2.

#include <Eigen/Core>

#include "controller/whole_body_qp_problem.h"

namespace mindstep::controller {

class ComTask {
 public:
  /// `weight`: w ≥ 0; `kp`: 1/s²; `kd`: 1/s; `mass`: kg; `gravity`: m/s², world.
  /// Sized for `max_contacts` (allocates; call once).
  ComTask(double weight, double kp, double kd, double mass, const Eigen::Vector3d& gravity,
          int max_contacts);

  /// Adds w AᵀA and −w Aᵀb to the w block of qp.H and qp.g and returns |c* − c|, m.
  /// `wrench_map`, `force_scale`: Γ of the contacts and s (ContactConstraints); `target`,
  /// `target_velocity`: c*, ċ*, world, m and m/s. No allocation.
  double add(const QpLayout& layout, const RobotDynamics& dynamics,
             const Eigen::MatrixXd& wrench_map, double force_scale, const Eigen::Vector3d& target,
             const Eigen::Vector3d& target_velocity, QpStorage& qp);

  /// The rows A of the last add(), 3 x 16 nc (first nw columns valid), 1/kg per unit w · N.
  const Eigen::MatrixXd& rows() const { return A_; }
  /// The target b of the last add(), m/s².
  const Eigen::Vector3d& target() const { return b_; }

 private:
  double weight_;
  double kp_;
  double kd_;
  double mass_;
  Eigen::Vector3d gravity_;
  Eigen::MatrixXd A_;  // 3 x 16 max_contacts
  Eigen::Vector3d b_ = Eigen::Vector3d::Zero();
};

}  // namespace mindstep::controller
