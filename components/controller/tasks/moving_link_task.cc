#include "controller/tasks/moving_link_task.h"

#include <utility>

#include "controller/tasks/orientation_error.h"

namespace mindstep::controller {

MovingLinkTask::MovingLinkTask(std::vector<SurfaceFrame> surfaces, const MovingLinkGains& gains,
                               int nv)
    : surfaces_(std::move(surfaces)),
      gains_(gains),
      J_(Eigen::MatrixXd::Zero(6, nv)),
      b_(Eigen::VectorXd::Zero(6)) {}

MovingLinkTask::Errors MovingLinkTask::add(const QpLayout& layout, const RobotDynamics& dynamics,
                                           int surface, const Eigen::Vector3d& position,
                                           const Eigen::Vector3d& target_velocity,
                                           const Eigen::Quaterniond& orientation, QpStorage& qp) {
  const dynamics::SimbodyRobot& robot = *dynamics.model;
  const SurfaceFrame& si = surfaces_[static_cast<std::size_t>(surface)];
  const Eigen::Isometry3d link_pose = robot.link_pose(si.link);
  const Eigen::Vector3d origin = link_pose * si.origin_in_link;
  const Eigen::Matrix3d rotation = link_pose.linear() * si.rotation_in_link;
  robot.frame_jacobian(si.link, si.origin_in_link, J_);
  const Eigen::Matrix<double, 6, 1> bias =
      robot.frame_bias_acceleration(si.link, si.origin_in_link);
  Eigen::Matrix<double, 6, 1> velocity;
  velocity.noalias() = J_ * dynamics.nu;
  const Eigen::Matrix3d target_rotation = orientation.normalized().toRotationMatrix();
  const Eigen::Vector3d position_error = position - origin;
  const Eigen::Vector3d rotation_error = orientation_error(target_rotation, rotation);
  b_.head<3>() = gains_.position_kp * position_error +
                 gains_.position_kd * (target_velocity - velocity.head<3>()) - bias.head<3>();
  b_.tail<3>() = gains_.orientation_kp * rotation_error -
                 gains_.orientation_kd * velocity.tail<3>() - bias.tail<3>();
  const int nv = layout.nv;
  const double w = gains_.weight;
  qp.H.topLeftCorner(nv, nv).noalias() += w * J_.transpose() * J_;
  qp.g.head(nv).noalias() -= w * J_.transpose() * b_;
  return Errors{position_error.norm(), rotation_error.norm()};
}

}  // namespace mindstep::controller
