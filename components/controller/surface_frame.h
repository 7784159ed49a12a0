#pragma once
// Where a robot contact surface sits on its link: what the contact constraints and the
// moving-link task need to place the surface frame from the link's pose each tick.

#include <Eigen/Core>
#include <array>
#include <vector>

#include "dynamics/simbody_robot.h"
#include "robot/robot_model.h"

namespace mindstep::controller {

/// One robot surface in the frame of its link (m; axes: the surface's, z its outward normal).
struct SurfaceFrame {
  int link = -1;  ///< SimbodyRobot link index
  Eigen::Vector3d origin_in_link = Eigen::Vector3d::Zero();
  Eigen::Matrix3d rotation_in_link = Eigen::Matrix3d::Identity();
  std::array<Eigen::Vector3d, 4> corners_in_link;  ///< ContactSurface corner order
};

/// The frames of `robot.surfaces`, in that order, on `model`'s links (built from `robot`).
/// Throws std::out_of_range (SimbodyRobot::link_index) when a surface names a link the model
/// does not have.
std::vector<SurfaceFrame> surface_frames(const robot::RobotModel& robot,
                                         const dynamics::SimbodyRobot& model);

}  // namespace mindstep::controller
