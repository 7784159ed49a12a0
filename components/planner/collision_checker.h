#pragma once
// Signed distances between the robot's collision primitives and the scene boxes, and between the
// robot's self-collision link pairs (FCL through libccd: GJK distances when apart, collision-query
// depths when penetrating).

#include <Eigen/Geometry>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "robot/collision_geometry.h"
#include "robot/kinematics.h"
#include "robot/robot_model.h"
#include "robot/scene.h"

namespace fcl {
template <typename S>
class CollisionGeometry;
}

namespace mindstep::planner {

/// One checked pair: a robot shape against a scene body, or two robot shapes (self-collision).
struct CollisionPair {
  std::size_t shape = 0;  ///< index in CollisionChecker::shapes()
  bool self = false;      ///< true: against robot shape `other`; false: scene body `other`
  std::size_t other = 0;
  std::string link;        ///< link of `shape`
  std::string other_name;  ///< link of the other shape, or the scene body name
};

/// Robot-vs-scene and self-collision distance queries. Mesh shapes are rejected (the planner
/// works on primitives). Not thread-safe (FCL geometry is shared read-only; no other state).
class CollisionChecker {
 public:
  /// Pairs: every robot shape against every scene body, and every shape pair of the model's
  /// self_collision_pairs. Throws std::invalid_argument on a mesh shape.
  CollisionChecker(const robot::RobotModel& model, const robot::Scene& scene,
                   const robot::KinematicTree& tree);
  ~CollisionChecker();
  CollisionChecker(const CollisionChecker&) = delete;
  CollisionChecker& operator=(const CollisionChecker&) = delete;

  const std::vector<robot::CollisionShape>& shapes() const { return shapes_; }
  const std::vector<CollisionPair>& pairs() const { return pairs_; }

  /// Signed distance (m; negative = minus the penetration depth) of pair `i` for link poses from
  /// KinematicTree::forward(). When a bounding-sphere bound proves the distance is at least
  /// `cutoff` (m), returns that bound (>= cutoff) without calling FCL.
  double distance(std::size_t i, const std::vector<Eigen::Isometry3d>& world_from_link,
                  double cutoff = std::numeric_limits<double>::infinity()) const;

 private:
  std::vector<robot::CollisionShape> shapes_;
  std::vector<std::size_t> shape_link_;  // link index per shape
  std::vector<double> shape_radius_;     // bounding-sphere radius about the shape origin, m
  std::vector<std::shared_ptr<fcl::CollisionGeometry<double>>> shape_geometry_;
  std::vector<robot::SceneBody> bodies_;
  std::vector<std::shared_ptr<fcl::CollisionGeometry<double>>> body_geometry_;
  std::vector<CollisionPair> pairs_;
};

}  // namespace mindstep::planner
