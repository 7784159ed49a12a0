#include "robot/fcl_geometry.h"

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>

namespace mindstep::robot {

std::shared_ptr<fcl::CollisionGeometryd> fcl_geometry(const CollisionShape& s) {
  switch (s.type) {
    case CollisionShape::Type::Box:
      return std::make_shared<fcl::Boxd>(2.0 * s.half_extents);
    case CollisionShape::Type::Cylinder:
      return std::make_shared<fcl::Cylinderd>(s.radius, s.length);
    case CollisionShape::Type::Sphere:
      return std::make_shared<fcl::Sphered>(s.radius);
    case CollisionShape::Type::Mesh:
      break;
  }
  return nullptr;
}

std::shared_ptr<fcl::CollisionGeometryd> fcl_geometry(const SceneBody& body) {
  return std::make_shared<fcl::Boxd>(2.0 * body.half_extents);
}

}  // namespace mindstep::robot
