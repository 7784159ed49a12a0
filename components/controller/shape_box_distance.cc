#include "controller/shape_box_distance.h"

#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include <cmath>

namespace mindstep::controller {

namespace {

// The inward normal of the face of the box (at `box_pose`, half sizes `half`) nearest to the
// box-frame point `local`, in world axes: what a point on or in the box is pushed out through.
Eigen::Vector3d nearest_face_inward(const Eigen::Isometry3d& box_pose, const Eigen::Vector3d& half,
                                    const Eigen::Vector3d& local) {
  Eigen::Index axis = 0;
  (local.cwiseAbs() - half).maxCoeff(&axis);
  return -(local[axis] >= 0.0 ? 1.0 : -1.0) * box_pose.linear().col(axis);
}

}  // namespace

bool shape_box_distance(const fcl::CollisionGeometry<double>& shape,
                        const Eigen::Isometry3d& shape_pose,
                        const fcl::CollisionGeometry<double>& box,
                        const Eigen::Isometry3d& box_pose, const Eigen::Vector3d& half_extents,
                        ShapeBoxDistance& out) {
  const fcl::Transform3d ts(shape_pose.matrix());
  const fcl::Transform3d tb(box_pose.matrix());
  fcl::DistanceRequestd request;
  request.enable_nearest_points = true;
  request.enable_signed_distance = false;  // GJK only: no EPA
  request.gjk_solver_type = fcl::GST_LIBCCD;
  fcl::DistanceResultd result;
  fcl::distance(&shape, ts, &box, tb, request, result);
  if (result.min_distance > 0.0) {
    out.distance = result.min_distance;
    out.on_shape = result.nearest_points[0];
    out.on_box = result.nearest_points[1];
    const Eigen::Vector3d gap = out.on_box - out.on_shape;
    if (gap.norm() > 1e-12) {
      out.direction = gap / gap.norm();
    } else {
      out.direction = nearest_face_inward(box_pose, half_extents, box_pose.inverse() * out.on_box);
    }
    return std::isfinite(out.distance) && out.on_shape.allFinite() && out.on_box.allFinite() &&
           out.direction.allFinite();
  }
  fcl::CollisionRequestd crequest(1, true);
  crequest.gjk_solver_type = fcl::GST_LIBCCD;
  fcl::CollisionResultd cresult;
  fcl::collide(&shape, ts, &box, tb, crequest, cresult);
  if (cresult.numContacts() == 0) {
    // Touching: the box's point nearest to the shape's origin, pushed out through its face.
    const Eigen::Vector3d local = box_pose.inverse() * shape_pose.translation();
    const Eigen::Vector3d nearest = local.cwiseMax(-half_extents).cwiseMin(half_extents);
    out.distance = 0.0;
    out.on_box = out.on_shape = box_pose * nearest;
    out.direction = nearest_face_inward(box_pose, half_extents, nearest);
    return out.on_box.allFinite() && out.direction.allFinite();
  }
  const fcl::Contactd& contact = cresult.getContact(0);
  // FCL's contact normal points from the first object (the shape) to the second (the box).
  out.distance = -contact.penetration_depth;
  out.direction = contact.normal.normalized();
  // The deepest points of each body along the normal, around the reported contact point.
  out.on_shape = contact.pos + 0.5 * contact.penetration_depth * out.direction;
  out.on_box = contact.pos - 0.5 * contact.penetration_depth * out.direction;
  return std::isfinite(out.distance) && out.direction.allFinite() && out.on_shape.allFinite() &&
         out.on_box.allFinite();
}

}  // namespace mindstep::controller
