#pragma once
// The robot's collision primitives read from the URDF <collision> elements, in a form FCL and the
// Simbody plant take directly.

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "robot/robot_model.h"

namespace mindstep::robot {

/// One <collision> element of a link. For a cylinder the axis is the z axis of `origin`.
struct CollisionShape {
  enum class Type { Box, Cylinder, Sphere, Mesh };
  std::string link;
  Type type = Type::Box;
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  ///< shape frame in the link frame
  Eigen::Vector3d half_extents = Eigen::Vector3d::Zero();    ///< box, m
  double radius = 0.0;                                       ///< cylinder/sphere, m
  double length = 0.0;                                       ///< cylinder, m
  std::string mesh_filename;                                 ///< mesh, as written in the URDF
  Eigen::Vector3d mesh_scale = Eigen::Vector3d::Ones();
};

/// Radius of a sphere about the shape frame's origin that contains the shape (m; a mesh's own
/// radius field, 0 unless set). Distance queries skip pairs whose spheres are far apart.
double bounding_radius(const CollisionShape& shape);

/// All collision shapes of the robot, links in URDF name order, elements in document order.
std::vector<CollisionShape> collision_shapes(const RobotModel& model);

/// Shapes of one link (empty when it has none).
std::vector<CollisionShape> collision_shapes(const RobotModel& model, const std::string& link);

}  // namespace mindstep::robot
