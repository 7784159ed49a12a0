#pragma once
// FCL objects for the robot's collision primitives and the scene boxes (test-side geometry
// checks; the robot library itself does not depend on FCL).

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>

#include <memory>
#include <stdexcept>

#include "robot/collision_geometry.h"
#include "robot/fcl_geometry.h"
#include "robot/scene.h"

namespace mindstep::robot::test {

inline std::shared_ptr<fcl::CollisionGeometryd> primitive_geometry(const CollisionShape& s) {
  if (auto g = robot::fcl_geometry(s)) return g;
  throw std::invalid_argument("primitive_geometry: meshes are not handled in these tests");
}

/// The shape placed in world, given its link's world pose.
inline fcl::CollisionObjectd fcl_object(const CollisionShape& s,
                                        const Eigen::Isometry3d& world_from_link) {
  return fcl::CollisionObjectd(primitive_geometry(s), world_from_link * s.origin);
}

inline fcl::CollisionObjectd fcl_object(const SceneBody& b) {
  return fcl::CollisionObjectd(robot::fcl_geometry(b), b.pose);
}

inline bool intersect(fcl::CollisionObjectd& a, fcl::CollisionObjectd& b) {
  fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  fcl::collide(&a, &b, request, result);
  return result.isCollision();
}

/// Lowest world z of a primitive (exact for boxes, cylinders, spheres).
inline double bottom_of(const CollisionShape& s, const Eigen::Isometry3d& world_from_link) {
  const Eigen::Isometry3d w = world_from_link * s.origin;
  const double cz = w.translation().z();
  switch (s.type) {
    case CollisionShape::Type::Box:
      return cz - w.linear().row(2).cwiseAbs().dot(s.half_extents);
    case CollisionShape::Type::Cylinder: {
      const double az = std::abs(w.linear()(2, 2));
      return cz - az * 0.5 * s.length - s.radius * std::sqrt(std::max(0.0, 1.0 - az * az));
    }
    case CollisionShape::Type::Sphere:
      return cz - s.radius;
    case CollisionShape::Type::Mesh:
      break;
  }
  throw std::invalid_argument("bottom_of: meshes are not handled in these tests");
}

}  // namespace mindstep::robot::test
