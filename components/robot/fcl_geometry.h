#pragma once
// FCL geometry of the robot's collision primitives and of scene boxes: the one conversion every
// collision query (planner, controller, tests) uses.

#include <fcl/geometry/collision_geometry.h>

#include <memory>

#include "robot/collision_geometry.h"
#include "robot/scene.h"

namespace mindstep::robot {

/// FCL box, cylinder (along z, centred) or sphere of a primitive, in the primitive's own frame
/// (place it at world_from_link * shape.origin). nullptr for a mesh shape: callers decide whether
/// that is an error (FCL has no primitive for it; convex hulls are not loaded here).
std::shared_ptr<fcl::CollisionGeometryd> fcl_geometry(const CollisionShape& shape);

/// FCL box of a scene body, in the body's frame (place it at body.pose).
std::shared_ptr<fcl::CollisionGeometryd> fcl_geometry(const SceneBody& body);

}  // namespace mindstep::robot
