#pragma once
// Distance from a robot link's collision shape to a scene box, with witness points, that never
// aborts. FCL's signed-distance query on libccd runs EPA in penetration, and Debian's FCL keeps
// its assertions: some penetrations (a shank grazing a step edge under a missed plant step)
// abort the whole controller process in ComputeVisiblePatch. Separated shapes therefore get
// libccd's GJK distance (no EPA); penetrating ones get the penetration of FCL's collision
// query (box-box and sphere-box specializations, MPR otherwise), and exactly touching ones the
// box's nearest point to the shape.

#include <Eigen/Geometry>
#include <memory>

namespace fcl {
template <typename S>
class CollisionGeometry;
}

namespace mindstep::controller {

struct ShapeBoxDistance {
  /// Signed distance, m: > 0 apart, 0 touching, < 0 penetrating (minus the depth).
  double distance = 0.0;
  Eigen::Vector3d on_shape = Eigen::Vector3d::Zero();  ///< world, m
  Eigen::Vector3d on_box = Eigen::Vector3d::Zero();    ///< world, m
  /// Unit direction from the shape toward the box (world); on both sides of contact
  /// distance = directionᵀ(on_box − on_shape) when the points differ.
  Eigen::Vector3d direction = Eigen::Vector3d::UnitZ();
};

/// `shape` at `shape_pose` (world) against the box of `half_extents` at `box_pose`, whose FCL
/// geometry is `box`. Returns false when FCL gives nothing usable (non-finite results).
bool shape_box_distance(const fcl::CollisionGeometry<double>& shape,
                        const Eigen::Isometry3d& shape_pose,
                        const fcl::CollisionGeometry<double>& box,
                        const Eigen::Isometry3d& box_pose, const Eigen::Vector3d& half_extents,
                        ShapeBoxDistance& out);

}  // namespace mindstep::controller
