#pragma once
// Compliant contact between the robot and the fixed scene boxes: points spread over every robot
// contact surface (soles, palms, ...) and over the links' collision primitives are tested against
// each scene box; each penetrating point gets a Hunt–Crossley normal force and a Coulomb-limited
// tangential spring-damper ("bristle") friction force. Applied through one SimTK::Force::Custom.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "dynamics/simbody.h"
#include "robot/scene.h"

namespace mindstep::dynamics {
class SimbodyRobot;
}  // namespace mindstep::dynamics

namespace mindstep::plant {

/// Contact parameters (plain data; the lead maps YAML onto it). Validated by ContactModel.
///
/// Normal law (Hunt & Crossley 1975), per point with penetration d >= 0 and rate d' (m/s):
///   f_n = max(0, k d^(3/2) (1 + 1.5 c d'))
/// Chosen over a linear spring-damper because its force starts at zero on touchdown (no impulsive
/// damping force, no "sticky" tensile force while separating) and its dissipation scales with the
/// impact like a coefficient of restitution 1 - (2/3) c v. Stiffness and tangential parameters are
/// given per robot surface and split evenly over its points, so refining the grid does not change
/// how far the robot sinks: for the whole surface pressed uniformly by d, F = stiffness d^(3/2).
///
/// Tangential law: a penetrating point is tied to an anchor on the scene by a spring-damper
/// f_t = -kt (p - a)_t - bt v_t; when |f_t| exceeds mu f_n the force is clipped to mu f_n and the
/// anchor slides along (Coulomb). A plain regularised Coulomb law (f_t = -mu f_n v_t/v_s) cannot
/// hold a foot still: with the 1-ms explicit step its stiction velocity v_s must be >= ~0.05 m/s
/// for stability, and a foot under a steady tangential load creeps at that scale (metres over the
/// paper's 300-s transition). The anchor is a Simbody discrete state variable, so a SimTK::State
/// copy carries it and runs are deterministic.
///
/// Defaults are sized for a 40–70 kg humanoid with ~0.5-kg feet at the 1-ms explicit step. The
/// binding mode is a foot rocking on the ground about its ankle (HRP-2 model: 0.0056 kg·m² in
/// pitch): contact stiffness there is ~3000 N·m/rad in single support (h·omega ≈ 0.75) and contact
/// damping ~2 N·m·s/rad (h·d/I ≈ 0.4), which leaves room for the ankle's own PD gains inside the
/// explicit stability region (h²omega² < 4 - 2·h·d/I). A foot carrying 570 N sinks ~2.3 mm.
/// The price of the small dissipation is a lively impact (restitution ≈ 0.9 at 0.6 m/s); the legs'
/// joint damping does the settling.
struct ContactConfig {
  /// Hunt–Crossley stiffness of a whole robot surface, N/m^1.5.
  double stiffness = 5.0e6;
  /// Hunt–Crossley dissipation c, s/m.
  double dissipation = 0.3;
  /// Tangential (bristle) stiffness of a whole surface, N/m.
  double tangential_stiffness = 5.0e4;
  /// Tangential damping of a whole surface, N·s/m.
  double tangential_damping = 50.0;
  /// Friction coefficient on scene faces that carry no scene contact surface.
  double default_friction = 0.7;
  /// Points per robot surface along its x and y axes (>= 2; corners are always included).
  int grid_x = 3;
  int grid_y = 3;
  /// Collide the links' URDF collision primitives (boxes, cylinders, spheres; meshes are skipped)
  /// with the scene, so that e.g. a shank or a toe hits a stair edge.
  bool link_collisions = true;
  /// Links whose primitives collide; empty = every link with a primitive.
  std::vector<std::string> collision_links;
  /// Extra collision boxes (e.g. for robots whose URDF has only meshes).
  struct LinkBox {
    std::string link;
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  ///< box centre frame in the link
    Eigen::Vector3d half_extents = Eigen::Vector3d::Zero();  ///< m
  };
  std::vector<LinkBox> extra_link_boxes;
  /// Normal and tangential parameters of one link-collision point (N/m^1.5, N/m, N·s/m); <= 0 means
  /// "same as one surface-grid point".
  double collision_point_stiffness = 0.0;
  double collision_point_tangential_stiffness = 0.0;
  double collision_point_tangential_damping = 0.0;
  /// Primitive points closer than this to a contact surface plane of their own link (or beyond
  /// it) are dropped: the surface grid already covers them, and counting them twice would carry
  /// part of the load outside the reported surface wrench. m.
  double surface_exclusion = 0.005;
};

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
