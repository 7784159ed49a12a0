#include "controller/tasks/base_orientation_task.h"

#include <Eigen/Geometry>

#include "controller/tasks/orientation_error.h"

namespace mindstep::controller {

double BaseOrientationTask::add(const QpLayout& layout, const dynamics::FloatingBaseState& state,
                                const Eigen::Matrix3d& target, QpStorage& qp) const {
  const double w = weight_;
  const Eigen::Vector3d err =
      orientation_error(target, state.base_orientation.normalized().toRotationMatrix());
  qp.H.topLeftCorner(layout.nx(), layout.nx()).diagonal().segment<3>(3).array() += w;
  qp.g.segment<3>(3) -= w * (kp_ * err - kd_ * state.base_angular_velocity);
  return err.norm();
}

}  // namespace mindstep::controller
