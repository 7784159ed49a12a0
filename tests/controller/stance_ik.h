#pragma once
// Test/tool helper: a whole-body stance posture for given robot-surface placements and a CoM
// ground-projection target, by damped Gauss-Newton on the kinematic tree (finite-difference
// Jacobian over the floating base and every actuated joint, joint limits clamped). It produced
// the postures of models/plans/*.yaml; the plan tests check them with forward kinematics alone.

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "robot/kinematics.h"
#include "robot/robot_model.h"

namespace mindstep::controller::test {

struct SurfaceTarget {
  std::string robot_surface;
  Eigen::Isometry3d pose;  ///< world pose the robot surface frame must take
};

struct StanceResult {
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  Eigen::VectorXd q;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  double max_position_error = 0.0;     ///< m, over the surface targets
  double max_orientation_error = 0.0;  ///< rad
  double com_xy_error = 0.0;           ///< m
};

/// Starts from (base, q) and pulls the surfaces onto their targets and the CoM's x-y onto
/// `com_xy`, staying close to the start posture in the redundant directions.
StanceResult solve_stance(const robot::RobotModel& model, const robot::KinematicTree& tree,
                          const std::vector<SurfaceTarget>& targets, const Eigen::Vector2d& com_xy,
                          Eigen::Isometry3d base, Eigen::VectorXd q, int iterations = 200);

}  // namespace mindstep::controller::test
