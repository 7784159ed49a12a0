#include "controller/tasks/com_task.h"

namespace mindstep::controller {

ComTask::ComTask(double weight, double kp, double kd, double mass, const Eigen::Vector3d& gravity,
                 int max_contacts)
    : weight_(weight),
      kp_(kp),
      kd_(kd),
      mass_(mass),
      gravity_(gravity),
      A_(Eigen::MatrixXd::Zero(3, kContactGenerators * max_contacts)) {}

double ComTask::add(const QpLayout& layout, const RobotDynamics& dynamics,
                    const Eigen::MatrixXd& wrench_map, double force_scale,
                    const Eigen::Vector3d& target, const Eigen::Vector3d& target_velocity,
                    QpStorage& qp) {
  const int nw = layout.nw();
  const double w = weight_;
  // The base translation rows of M nu are the total linear momentum m ċ, which spares the CoM
  // Jacobian (one station Jacobian per body).
  const Eigen::Vector3d com = dynamics.model->center_of_mass();
  const Eigen::Vector3d com_velocity = (dynamics.M.topRows<3>() * dynamics.nu) / mass_;
  b_ = kp_ * (target - com) + kd_ * (target_velocity - com_velocity) - gravity_;
  A_.leftCols(nw) = (force_scale / mass_) * wrench_map.topLeftCorner(3, nw);
  if (nw > 0) {
    const int nv = layout.nv;
    const auto A = A_.leftCols(nw);
    qp.H.block(nv, nv, nw, nw).noalias() += w * A.transpose() * A;
    qp.g.segment(nv, nw).noalias() -= w * A.transpose() * b_;
  }
  return (target - com).norm();
}

}  // namespace mindstep::controller
