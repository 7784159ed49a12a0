#pragma once
// The collision-avoidance rows of the whole-body QP: self-collision and scene-collision velocity
// dampers (self_collision_dampers.h, scene_collision_dampers.h), rows on nudot only, placed after
// the torque limits. Which (link, scene body) pairs are left out follows the tick's targets: the
// links standing on a body through an active contact, and the moving link coming down onto its
// goal surface (but not through the goal body's other faces: what stalls the foot against a step
// edge in the paper's Figure 9).

#include <memory>

#include "controller/fsm.h"
#include "controller/scene_collision_dampers.h"
#include "controller/self_collision_dampers.h"
#include "controller/whole_body_qp_problem.h"
#include "dynamics/simbody_robot.h"
#include "robot/robot_model.h"
#include "robot/scene.h"

namespace mindstep::controller {

struct WholeBodyQpOutput;

class CollisionConstraints {
 public:
  /// Builds the self-collision dampers when `self_collision` and the scene-collision dampers when
  /// `scene_collision` (each may be off). Throws std::invalid_argument for a bad config.
  CollisionConstraints(const robot::RobotModel& robot, const dynamics::SimbodyRobot& model,
                       const robot::Scene& scene, bool self_collision,
                       const SelfCollisionConfig& self_config, bool scene_collision,
                       const SceneCollisionConfig& scene_config, double time_step);
  ~CollisionConstraints();
  CollisionConstraints(const CollisionConstraints&) = delete;
  CollisionConstraints& operator=(const CollisionConstraints&) = delete;

  /// Upper bound on the rows assemble() writes.
  int max_rows() const { return max_rows_; }

  /// Writes the damper rows from row `first_row` of qp.C (w columns zero, c_upper = +inf; qp.C
  /// must have first_row + max_rows() rows) at the model's state and returns the row after the
  /// last one written. Reports the smallest self and scene distances (and the closest scene
  /// pair) in `out`. 1 kHz path: allocates only inside FCL and the model's Jacobians.
  int assemble(const QpLayout& layout, const RobotDynamics& dynamics, const FsmOutput& targets,
               int first_row, QpStorage& qp, WholeBodyQpOutput& out);

 private:
  std::unique_ptr<SelfCollisionDampers> self_;    // null when avoidance is off
  std::unique_ptr<SceneCollisionDampers> scene_;  // null when avoidance is off
  SceneCollisionDampers::Exclusions exclusions_;
  double time_step_ = 1e-3;
  int max_rows_ = 0;
};

}  // namespace mindstep::controller
