#pragma once
// Self-collision avoidance of the whole-body QP as velocity-damper constraints (paper §5):
// for each pair of robot collision shapes on the manifest's self_collision_pairs closer than the
// influence distance d_i, the distance d between them (FCL, nearest points p_a, p_b, world) must
// satisfy
//     ḋ + Δt d̈ ≥ −ξ (d − d_s) / (d_i − d_s),
// with ḋ = nᵀ(v_b − v_a), n = (p_b − p_a)/d, and d̈ ≈ nᵀ(J_b − J_a) nudot + nᵀ(J̇_b − J̇_a) nu (the
// rotation of n is neglected), one inequality row on nudot per close pair.

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "dynamics/simbody_robot.h"
#include "robot/robot_model.h"

namespace mindstep::controller {

struct SelfCollisionConfig {
  /// d_i, m: pairs farther apart get no constraint.
  double influence_distance = 0.05;
  /// d_s, m (0 ≤ d_s < d_i): the damper stops the approach there.
  double safety_distance = 0.01;
  /// ξ, m/s.
  double gain = 0.2;
  /// The separating acceleration a row may demand is clipped to this, m/s².
  double max_acceleration = 50.0;

  /// Throws std::invalid_argument naming the field and the value.
  void validate() const;
};

class SelfCollisionDampers {
 public:
  /// One entry per (shape of link a, shape of link b) for every manifest pair; mesh shapes are
  /// skipped. Throws std::invalid_argument for a bad config, std::out_of_range for an unknown link.
  SelfCollisionDampers(const robot::RobotModel& model, const dynamics::SimbodyRobot& robot,
                       const SelfCollisionConfig& config = {});
  ~SelfCollisionDampers();
  SelfCollisionDampers(const SelfCollisionDampers&) = delete;
  SelfCollisionDampers& operator=(const SelfCollisionDampers&) = delete;

  /// Upper bound on the rows assemble() writes.
  int num_shape_pairs() const;

  /// At robot's current state (nu its generalized velocity, dt the control period, s): writes one
  /// row C_k (nv columns) and lower bound l_k (C_k nudot ≥ l_k) per close pair into the first rows
  /// of C and lower (each at least num_shape_pairs() rows) and returns how many. 1 kHz path.
  int assemble(const dynamics::SimbodyRobot& robot, const Eigen::Ref<const Eigen::VectorXd>& nu,
               double dt, Eigen::Ref<Eigen::MatrixXd> C, Eigen::Ref<Eigen::VectorXd> lower);

  /// Smallest shape-pair distance found by the last assemble() (m; +inf without pairs). Pairs
  /// whose bounding spheres are at least d_i apart count with that lower bound (no GJK query);
  /// a negative value means some pair is in collision.
  double min_distance() const { return min_distance_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  SelfCollisionConfig config_;
  double min_distance_ = 0.0;
};

}  // namespace mindstep::controller
