#pragma once
// Collision avoidance between the robot and the scene's fixed boxes in the whole-body QP, as
// velocity-damper constraints (paper §5, after Faverjon and Tournassoud 1987): for each (robot
// collision shape, scene body) pair closer than the influence distance d_i, with d their FCL
// distance, p the witness point on the link, q the one on the box and n = (q − p)/d (link → box),
//     ḋ + Δt d̈ ≥ −ξ (d − d_s) / (d_i − d_s),
// where the box is fixed, so ḋ = −nᵀ J_p nu and d̈ ≈ −nᵀ (J_p nudot + J̇_p nu) (the rotation of n is
// neglected): one inequality row on nudot per close pair, in the format of SelfCollisionDampers.
//
// A robot surface in contact with a scene body is at distance 0 from it; so is a foot that the
// controller is putting down on its goal surface. The caller says, every tick, which (link, body)
// pairs to leave out through an Exclusions mask that it allocates once (make_exclusions()):
// either the whole pair (an established contact), or only its approach from above the goal
// surface (a landing foot: it may come down onto the step top but is still kept off the step's
// front face and edge, which is what stalls the foot in the paper's Figure 9).

#include <Eigen/Core>
#include <limits>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "dynamics/simbody_robot.h"
#include "robot/robot_model.h"
#include "robot/scene.h"

namespace mindstep::controller {

struct SceneCollisionConfig {
  /// d_i, m: pairs farther apart get no constraint.
  double influence_distance = 0.05;
  /// d_s, m (0 ≤ d_s < d_i): the damper stops the approach there.
  double safety_distance = 0.01;
  /// ξ, m/s.
  double gain = 0.2;
  /// The separating acceleration a row may demand is clipped to this, m/s².
  double max_acceleration = 50.0;
  /// Landing pairs (allow_landing) skip a row when n is within this angle of the goal surface's
  /// inward normal, rad, in (0, π/2).
  double landing_cone = 0.5;
  /// Robot links checked against every scene body. Empty: every link with a primitive (non-mesh)
  /// collision shape, the root included (a waist can meet a handrail; the bounding early-out
  /// makes far pairs nearly free).
  std::vector<std::string> links;

  /// Throws std::invalid_argument naming the field and the value (link names are checked
  /// against the robot by SceneCollisionDampers).
  void validate() const;
};

class SceneCollisionDampers {
 public:
  /// Which (checked link, scene body) pairs assemble() skips this tick. Sized by
  /// make_exclusions(); clear() and the exclude calls never allocate.
  class Exclusions {
   public:
    Exclusions() = default;
    /// Nothing excluded.
    void clear();
    /// Skips (checked link `slot`, scene body `body`); see SceneCollisionDampers::link_slot.
    /// Out-of-range indices are ignored (a link the dampers do not check has nothing to skip).
    void exclude(int slot, int body);
    bool excluded(int slot, int body) const;
    /// Scene surface the pair is landing on (SceneCollisionDampers::allow_landing), -1 if none.
    int landing(int slot, int body) const;

   private:
    friend class SceneCollisionDampers;
    static constexpr int kNone = -1;
    static constexpr int kExcluded = -2;
    // Slot-major, num_bodies_ per slot: kNone, kExcluded or the landing scene surface index.
    std::vector<int> mask_;
    int num_slots_ = 0;
    int num_bodies_ = 0;
  };

  /// The pair of the smallest distance found by the last assemble().
  struct ClosestPair {
    const std::string* link = nullptr;  ///< robot link name; nullptr when there was no pair
    const std::string* body = nullptr;  ///< scene body name
    double distance = std::numeric_limits<double>::infinity();  ///< m, as min_distance()
  };

  /// What produced row k of the last assemble() (for reports, rendering and tests).
  struct RowInfo {
    const std::string* link = nullptr;                     ///< robot link name
    const std::string* body = nullptr;                     ///< scene body name
    double distance = 0.0;                                 ///< d, m (negative: penetration depth)
    Eigen::Vector3d link_point = Eigen::Vector3d::Zero();  ///< witness point on the link, world
    Eigen::Vector3d body_point = Eigen::Vector3d::Zero();  ///< witness point on the box, world
    Eigen::Vector3d normal = Eigen::Vector3d::Zero();      ///< n, unit, link → box, world
  };

  /// One entry per (primitive shape of a checked link, scene body); mesh shapes are skipped.
  /// Throws std::invalid_argument for a bad config, for an unknown or duplicate link in
  /// config.links, or for a listed link without any primitive collision shape.
  SceneCollisionDampers(const robot::RobotModel& model, const dynamics::SimbodyRobot& robot,
                        const robot::Scene& scene, const SceneCollisionConfig& config = {});
  ~SceneCollisionDampers();
  SceneCollisionDampers(const SceneCollisionDampers&) = delete;
  SceneCollisionDampers& operator=(const SceneCollisionDampers&) = delete;

  /// Upper bound on the rows assemble() writes.
  int num_shape_pairs() const;
  /// Number of checked links and of scene bodies (the Exclusions dimensions).
  int num_links() const;
  int num_bodies() const;
  /// Slot of a robot link among the checked links, -1 when it is not checked.
  int link_slot(std::string_view link) const;
  /// Index of a scene body in scene.bodies, -1 when absent.
  int body_index(std::string_view body) const;

  /// A mask of the right size with nothing excluded (allocates: call once, reuse every tick).
  Exclusions make_exclusions() const;
  /// Excludes the link carrying robot surface `robot_surface` (index in model.surfaces) against
  /// the body carrying scene surface `scene_surface` (index in scene.surfaces): for an active
  /// contact (and, bluntly, for a moving link and its goal; allow_landing keeps the goal body's
  /// faces other than the goal surface guarded, which Figure 9's stall needs). Throws
  /// std::out_of_range for an index outside those lists. No allocation.
  void exclude_contact(Exclusions& exclusions, int robot_surface, int scene_surface) const;
  /// Lets the link of robot surface `robot_surface` come down onto scene surface
  /// `scene_surface`: its rows against that surface's body are skipped while n points into the
  /// surface (within config.landing_cone of its inward normal), kept otherwise (the box's other
  /// faces and edges). A pair already excluded stays excluded. Throws std::out_of_range like
  /// exclude_contact. No allocation.
  void allow_landing(Exclusions& exclusions, int robot_surface, int scene_surface) const;

  /// At robot's current state (nu its generalized velocity, dt the control period, s): writes one
  /// row C_k (nv columns) and lower bound l_k (C_k nudot ≥ l_k) per close pair not in
  /// `exclusions` into the first rows of C and lower (each at least num_shape_pairs() rows) and
  /// returns how many. Throws std::invalid_argument for a mask not made by this object.
  /// 1 kHz path: allocates only inside FCL's distance queries and SimbodyRobot::frame_jacobian
  /// (called at most once per link that gets a row; it dominates the cost, ~10 µs on HRP-2).
  int assemble(const dynamics::SimbodyRobot& robot, const Eigen::Ref<const Eigen::VectorXd>& nu,
               double dt, const Exclusions& exclusions, Eigen::Ref<Eigen::MatrixXd> C,
               Eigen::Ref<Eigen::VectorXd> lower);

  /// Smallest distance over the pairs the last assemble() did not exclude, nor skip as landing
  /// (m; +inf without pairs). Pairs whose shape's bounding sphere is at least d_i from the box
  /// count with that lower bound (no GJK query); a negative value is a penetration depth.
  double min_distance() const { return closest_.distance; }
  /// The pair behind min_distance() (for the controller's stall report: "LLEG_LINK5 held by step").
  const ClosestPair& closest_pair() const { return closest_; }
  /// Row k (0 ≤ k < the last assemble()'s count) of the last assemble().
  const RowInfo& row_info(int k) const;

 private:
  struct Impl;
  void check_surfaces(int robot_surface, int scene_surface) const;
  std::unique_ptr<Impl> impl_;
  SceneCollisionConfig config_;
  ClosestPair closest_;
};

}  // namespace mindstep::controller
