#pragma once
// The parameters of the plant's compliant contact (plant/contact_model.h), apart from the model so
// that configuring the plant does not need Simbody.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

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

}  // namespace mindstep::plant
