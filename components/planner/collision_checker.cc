#include "planner/collision_checker.h"

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "robot/fcl_geometry.h"

namespace mindstep::planner {

namespace {

std::shared_ptr<fcl::CollisionGeometryd> make_geometry(const robot::CollisionShape& s) {
  if (auto g = robot::fcl_geometry(s)) return g;
  throw std::invalid_argument("CollisionChecker: link '" + s.link +
                              "' has a mesh collision shape ('" + s.mesh_filename +
                              "'); the planner handles boxes, cylinders and spheres");
}

}  // namespace

CollisionChecker::CollisionChecker(const robot::RobotModel& model, const robot::Scene& scene,
                                   const robot::KinematicTree& tree)
    : shapes_(robot::collision_shapes(model)), bodies_(scene.bodies) {
  for (const robot::CollisionShape& s : shapes_) {
    shape_link_.push_back(tree.link_index(s.link));
    shape_radius_.push_back(robot::bounding_radius(s));
    shape_geometry_.push_back(make_geometry(s));
  }
  for (const robot::SceneBody& b : bodies_) {
    body_geometry_.push_back(std::make_shared<fcl::Boxd>(2.0 * b.half_extents));
  }
  for (std::size_t i = 0; i < shapes_.size(); ++i) {
    for (std::size_t b = 0; b < bodies_.size(); ++b) {
      pairs_.push_back({i, false, b, shapes_[i].link, bodies_[b].name});
    }
  }
  for (const auto& [a, b] : model.self_collision_pairs) {
    for (std::size_t i = 0; i < shapes_.size(); ++i) {
      for (std::size_t j = 0; j < shapes_.size(); ++j) {
        if (shapes_[i].link == a && shapes_[j].link == b) {
          pairs_.push_back({i, true, j, a, b});
        }
      }
    }
  }
}

CollisionChecker::~CollisionChecker() = default;

double CollisionChecker::distance(std::size_t i,
                                  const std::vector<Eigen::Isometry3d>& world_from_link,
                                  double cutoff) const {
  if (i >= pairs_.size()) {
    throw std::invalid_argument("CollisionChecker::distance: pair " + std::to_string(i) + " of " +
                                std::to_string(pairs_.size()));
  }
  const CollisionPair& p = pairs_[i];
  const Eigen::Isometry3d a = world_from_link.at(shape_link_[p.shape]) * shapes_[p.shape].origin;
  Eigen::Isometry3d b;
  std::shared_ptr<fcl::CollisionGeometry<double>> gb;
  double bound = 0.0;
  if (p.self) {
    b = world_from_link.at(shape_link_[p.other]) * shapes_[p.other].origin;
    gb = shape_geometry_[p.other];
    bound = (a.translation() - b.translation()).norm() - shape_radius_[p.shape] -
            shape_radius_[p.other];
  } else {
    const robot::SceneBody& body = bodies_[p.other];
    b = body.pose;
    gb = body_geometry_[p.other];
    // Distance from the bounding-sphere centre to the box, minus the radius.
    const Eigen::Vector3d local = body.pose.inverse() * a.translation();
    const Eigen::Vector3d outside = (local.cwiseAbs() - body.half_extents).cwiseMax(0.0);
    bound = outside.norm() - shape_radius_[p.shape];
  }
  if (bound >= cutoff) {
    return bound;
  }
  // Separated shapes: GJK distance. FCL's signed-distance EPA asserts on some deep
  // penetrations, so penetration depth comes from the collision query (box-box, sphere-box
  // specializations; MPR otherwise) instead.
  fcl::DistanceRequestd request;
  request.enable_signed_distance = false;
  request.enable_nearest_points = false;
  request.gjk_solver_type = fcl::GST_LIBCCD;
  // The optimizer differentiates distances numerically: the default 1e-6 m GJK tolerance would
  // swamp the finite-difference steps.
  request.distance_tolerance = 1e-10;
  fcl::DistanceResultd result;
  const fcl::Transform3d ta(a.matrix()), tb(b.matrix());
  fcl::distance(shape_geometry_[p.shape].get(), ta, gb.get(), tb, request, result);
  if (result.min_distance > 0.0) {
    return result.min_distance;
  }
  fcl::CollisionRequestd crequest(1, true);
  crequest.gjk_solver_type = fcl::GST_LIBCCD;
  fcl::CollisionResultd cresult;
  fcl::collide(shape_geometry_[p.shape].get(), ta, gb.get(), tb, crequest, cresult);
  if (cresult.numContacts() == 0) {
    return 0.0;  // touching
  }
  return -cresult.getContact(0).penetration_depth;
}

}  // namespace mindstep::planner
