#include "controller/tasks/posture_task.h"

namespace mindstep::controller {

void PostureTask::add(const QpLayout& layout, const dynamics::FloatingBaseState& state,
                      const Eigen::VectorXd& joint_target, QpStorage& qp) const {
  const int n = layout.n;
  const double w = weight_;
  qp.H.topLeftCorner(layout.nx(), layout.nx()).diagonal().segment(6, n).array() += w;
  qp.g.segment(6, n) -=
      w * (kp_ * (joint_target - state.joint_positions) - kd_ * state.joint_velocities);
}

}  // namespace mindstep::controller
