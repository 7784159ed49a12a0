#pragma once
// Robot states to render: the scene's initial state, a state file (YAML) or the rows of a
// recorded run (CSV).

#include <Eigen/Geometry>
#include <filesystem>
#include <string>
#include <vector>

#include "robot/kinematics.h"
#include "robot/robot_model.h"
#include "robot/scene.h"

namespace mindstep::render {

struct RobotState {
  double t = 0.0;                                               ///< s (recorded runs; 0 otherwise)
  Eigen::Isometry3d base_pose = Eigen::Isometry3d::Identity();  ///< root link -> world
  Eigen::VectorXd q;                                            ///< rad, the model's actuated order
};

/// The scene's initial state (base pose and posture).
RobotState initial_state(const robot::Scene& scene, const robot::KinematicTree& tree);

/// Named postures: "half_sitting" (from the robot manifest; throws when it has none) or "zero".
/// Throws std::invalid_argument naming the posture otherwise.
Eigen::VectorXd named_posture(const std::string& name, const robot::RobotModel& robot,
                              const robot::KinematicTree& tree);

/// A state file:
///   base_pose: {xyz: [x, y, z], rpy: [r, p, y]}    # optional, default: `fallback`'s
///   posture: half_sitting | zero | {joint: rad}     # optional, default: `fallback`'s; a map must
///                                                   # give every actuated joint
///   joints: {joint: rad}                            # optional overrides on top of the posture
/// Strict: unknown keys, unknown joints and values outside the joint limits are errors naming the
/// file and the element (std::runtime_error).
RobotState load_state_yaml(const std::filesystem::path& file, const robot::RobotModel& robot,
                           const robot::KinematicTree& tree, const RobotState& fallback);

/// A recorded run: one row per sample, comma separated,
///   t, base_x, base_y, base_z, qw, qx, qy, qz, q_1 ... q_n
/// (s; m, root link origin in world; unit quaternion root link -> world; rad in the model's
/// actuated order). An optional first line that does not start with a number is a header; when it
/// names more than 8 columns, columns 9.. must be the actuated joint names in order. Blank lines
/// and lines starting with '#' are ignored. Errors name the file, line and column
/// (std::runtime_error): wrong column count, non-numbers, a quaternion whose norm is not within
/// 1e-3 of 1, time going backwards.
std::vector<RobotState> load_run_csv(const std::filesystem::path& file,
                                     const robot::RobotModel& robot);

}  // namespace mindstep::render
