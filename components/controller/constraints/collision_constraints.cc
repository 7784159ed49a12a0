#include "controller/constraints/collision_constraints.h"

#include <limits>

#include "controller/whole_body_qp.h"

namespace mindstep::controller {

CollisionConstraints::CollisionConstraints(
    const robot::RobotModel& robot, const dynamics::SimbodyRobot& model, const robot::Scene& scene,
    bool self_collision, const SelfCollisionConfig& self_config, bool scene_collision,
    const SceneCollisionConfig& scene_config, double time_step)
    : time_step_(time_step) {
  if (self_collision) {
    self_ = std::make_unique<SelfCollisionDampers>(robot, model, self_config);
    max_rows_ = self_->num_shape_pairs();
  }
  if (scene_collision) {
    scene_ = std::make_unique<SceneCollisionDampers>(robot, model, scene, scene_config);
    exclusions_ = scene_->make_exclusions();
    max_rows_ += scene_->num_shape_pairs();
  }
}

CollisionConstraints::~CollisionConstraints() = default;

int CollisionConstraints::assemble(const QpLayout& layout, const RobotDynamics& dynamics,
                                   const FsmOutput& targets, int first_row, QpStorage& qp,
                                   WholeBodyQpOutput& out) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const int nv = layout.nv;
  const int nw = layout.nw();
  int m_in = first_row;
  if (self_) {
    const int rows = self_->assemble(*dynamics.model, dynamics.nu, time_step_,
                                     qp.C.block(first_row, 0, max_rows_, nv),
                                     qp.c_lower.segment(first_row, max_rows_));
    qp.C.block(first_row, nv, rows, nw).setZero();
    qp.c_upper.segment(first_row, rows).setConstant(kInf);
    m_in = first_row + rows;
    out.min_self_distance = self_->min_distance();
  }
  out.scene_closest_link = out.scene_closest_body = nullptr;
  if (scene_) {
    exclusions_.clear();
    for (const ActiveContact& c : targets.active_contacts) {
      scene_->exclude_contact(exclusions_, c.robot_surface, c.scene_surface);
    }
    if (targets.moving_surface >= 0 && targets.moving_scene_surface >= 0) {
      scene_->allow_landing(exclusions_, targets.moving_surface, targets.moving_scene_surface);
    }
    const int free_rows = static_cast<int>(qp.C.rows()) - m_in;
    const int rows =
        scene_->assemble(*dynamics.model, dynamics.nu, time_step_, exclusions_,
                         qp.C.block(m_in, 0, free_rows, nv), qp.c_lower.segment(m_in, free_rows));
    qp.C.block(m_in, nv, rows, nw).setZero();
    qp.c_upper.segment(m_in, rows).setConstant(kInf);
    m_in += rows;
    const SceneCollisionDampers::ClosestPair& closest = scene_->closest_pair();
    out.min_scene_distance = closest.distance;
    out.scene_closest_link = closest.link;
    out.scene_closest_body = closest.body;
  }
  return m_in;
}

}  // namespace mindstep::controller
