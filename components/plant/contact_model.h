#pragma once
// Compliant contact between the robot and the fixed scene boxes: points spread over every robot
// contact surface (soles, palms, ...) and over the links' collision primitives are tested against
// each scene box; each penetrating point gets a Hunt–Crossley normal force and a Coulomb-limited
// tangential spring-damper ("bristle") friction force. Applied through one SimTK::Force::Custom.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "dynamics/simbody.h"
#include "plant/contact_config.h"
#include "robot/scene.h"

namespace mindstep::dynamics {
class SimbodyRobot;
}  // namespace mindstep::dynamics

namespace mindstep::plant {

/// Contact state of one robot surface (the scene's action on the robot).
struct SurfaceContact {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();   ///< N, world frame
  Eigen::Vector3d torque = Eigen::Vector3d::Zero();  ///< N·m about the surface origin, world
  bool in_contact = false;
  double max_penetration = 0.0;  ///< deepest point, m
  int active_points = 0;
};

/// Contact of one link's collision primitives with the scene.
struct LinkCollision {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();  ///< N, world frame (scene on robot)
  bool in_contact = false;
  double max_penetration = 0.0;  ///< m
};

/// Contact forces of one state (Simbody cache, valid once the state is realized to Velocity).
struct ContactResult {
  std::vector<SurfaceContact> surfaces;        ///< RobotModel::surfaces order
  std::vector<LinkCollision> links;            ///< ContactModel::collision_links() order
  std::vector<SimTK::SpatialVec> body_forces;  ///< per Simbody body index (world, at origin)
  struct Anchor {
    SimTK::Vec3 point{0.0};  ///< world, m
    int box = -1;            ///< scene box the point is tied to; -1 = free
  };
  std::vector<Anchor> next_anchors;  ///< anchors after this state's friction update, per point
};

/// The contact model. Construct it inside SimbodyRobot's ForceInstaller (it adds its force element
/// to the system); it must outlive the system (the force element points to it).
class ContactModel {
 public:
  /// Throws std::invalid_argument naming the element for a bad configuration or scene (non-positive
  /// sizes, a surface on an unknown link or body, unknown collision links, ...).
  ContactModel(const dynamics::SimbodyRobot& robot, const robot::Scene& scene,
               const ContactConfig& config, SimTK::GeneralForceSubsystem& forces);

  /// Contact forces of a state of the robot's system realized to Velocity.
  const ContactResult& result(const SimTK::State& state) const;
  /// Moves the friction anchors to the values computed at this state (call once per step, after
  /// reading the state's accelerations and before changing q or u). 1 kHz: no allocation.
  void advance_anchors(SimTK::State& state) const;
  /// Frees every anchor (after teleporting the robot).
  void clear_anchors(SimTK::State& state) const;

  const std::vector<std::string>& surface_names() const { return surface_names_; }
  const std::vector<std::string>& collision_links() const { return collision_link_names_; }
  int num_points() const { return static_cast<int>(points_.size()); }
  /// World positions of a robot surface's grid points at a state realized to Position.
  std::vector<Eigen::Vector3d> surface_points(const SimTK::State& state, int surface) const;
  /// Signed distance of a world point to the boundary of a scene box, m (negative inside).
  double signed_distance(const Eigen::Vector3d& p, int box) const;
  int num_boxes() const { return static_cast<int>(boxes_.size()); }
  const ContactConfig& config() const { return config_; }

  /// Implementation detail, public for the force element.
  struct Point {
    SimTK::MobilizedBodyIndex body;
    SimTK::Vec3 station;  ///< in the body frame, m
    double k, kt, bt;     ///< per-point normal/tangential parameters
  };
  struct Group {  ///< points of one surface or one link primitive, culled together
    SimTK::MobilizedBodyIndex body;
    SimTK::Vec3 centre;          ///< bounding sphere centre, body frame
    double radius;               ///< m
    int first, last;             ///< point range [first, last)
    int surface;                 ///< surface index or -1
    int link;                    ///< collision link index or -1
    SimTK::Vec3 surface_origin;  ///< surface origin, body frame (surfaces only)
  };
  struct Box {
    SimTK::Transform X_GB;
    SimTK::Vec3 half;
    double friction[6];  ///< faces +x, -x, +y, -y, +z, -z
    double radius;       ///< bounding radius (inf for unbounded boxes)
  };

 private:
  friend class ContactForceImpl;
  struct SurfacePlane;
  struct Primitive;
  // The set-up steps of the constructor, in its order. A grid of points per robot surface, with
  // the given per-point parameters; returns the surfaces' planes.
  std::vector<SurfacePlane> add_surface_points(const dynamics::SimbodyRobot& robot, double k_point,
                                               double kt_point, double bt_point);
  // The collision shapes of ContactConfig::collision_links (all links when empty) and the extra
  // link boxes; validates both lists.
  std::vector<Primitive> collision_primitives(const dynamics::SimbodyRobot& robot) const;
  // A group per primitive of the points no robot surface of its link covers, with the given
  // per-point parameters.
  void add_collision_points(const dynamics::SimbodyRobot& robot,
                            const std::vector<Primitive>& prims,
                            const std::vector<SurfacePlane>& planes, double kc, double ktc,
                            double btc);
  // A primitive's points (link frame) outside every surface plane of `link`.
  std::vector<Eigen::Vector3d> uncovered_points(const Primitive& p, int link,
                                                const std::vector<SurfacePlane>& planes) const;
  // The scene's boxes, with each face's friction from the scene surface facing its way.
  void add_scene_boxes(const robot::Scene& scene);
  void compute(const SimTK::State& state, ContactResult& out) const;
  const ContactResult::Anchor* anchors(const SimTK::State& state) const;

  ContactConfig config_;
  const SimTK::SimbodyMatterSubsystem* matter_ = nullptr;
  const SimTK::GeneralForceSubsystem* forces_ = nullptr;
  std::vector<Point> points_;
  std::vector<Group> groups_;
  std::vector<Box> boxes_;
  std::vector<std::string> surface_names_;
  std::vector<std::string> collision_link_names_;
  int num_bodies_ = 0;
  double dissipation_ = 0.0;
  mutable SimTK::DiscreteVariableIndex anchor_index_;
  mutable SimTK::CacheEntryIndex result_index_;
  mutable std::vector<ContactResult::Anchor> scratch_;
  mutable std::vector<char> near_;  // per box, during compute()
};

}  // namespace mindstep::plant
