#include "robot/collision_geometry.h"

#include <cmath>
#include <stdexcept>

namespace mindstep::robot {
namespace {

void append_link(const urdf::Link& link, std::vector<CollisionShape>& out) {
  for (const urdf::CollisionSharedPtr& c : link.collision_array) {
    if (!c || !c->geometry) {
      continue;
    }
    CollisionShape s;
    s.link = link.name;
    s.origin = pose_from_urdf(c->origin);
    switch (c->geometry->type) {
      case urdf::Geometry::BOX: {
        const auto& b = static_cast<const urdf::Box&>(*c->geometry);
        s.type = CollisionShape::Type::Box;
        s.half_extents = 0.5 * Eigen::Vector3d(b.dim.x, b.dim.y, b.dim.z);
        break;
      }
      case urdf::Geometry::CYLINDER: {
        const auto& cy = static_cast<const urdf::Cylinder&>(*c->geometry);
        s.type = CollisionShape::Type::Cylinder;
        s.radius = cy.radius;
        s.length = cy.length;
        break;
      }
      case urdf::Geometry::SPHERE: {
        const auto& sp = static_cast<const urdf::Sphere&>(*c->geometry);
        s.type = CollisionShape::Type::Sphere;
        s.radius = sp.radius;
        break;
      }
      case urdf::Geometry::MESH: {
        const auto& m = static_cast<const urdf::Mesh&>(*c->geometry);
        s.type = CollisionShape::Type::Mesh;
        s.mesh_filename = m.filename;
        s.mesh_scale = Eigen::Vector3d(m.scale.x, m.scale.y, m.scale.z);
        break;
      }
    }
    out.push_back(std::move(s));
  }
}

}  // namespace

std::vector<CollisionShape> collision_shapes(const RobotModel& model) {
  std::vector<urdf::LinkSharedPtr> links;
  model.urdf->getLinks(links);
  std::vector<CollisionShape> out;
  for (const auto& l : links) {
    append_link(*l, out);
  }
  return out;
}

std::vector<CollisionShape> collision_shapes(const RobotModel& model, const std::string& link) {
  const urdf::LinkConstSharedPtr l = model.urdf->getLink(link);
  if (!l) {
    throw std::out_of_range("robot '" + model.name + "': no link named '" + link + "'");
  }
  std::vector<CollisionShape> out;
  append_link(*l, out);
  return out;
}

double bounding_radius(const CollisionShape& s) {
  switch (s.type) {
    case CollisionShape::Type::Box:
      return s.half_extents.norm();
    case CollisionShape::Type::Cylinder:
      return std::hypot(s.radius, 0.5 * s.length);
    default:
      return s.radius;
  }
}

}  // namespace mindstep::robot
