#include "plant/standing_controller.h"

#include <Eigen/Cholesky>
#include <Eigen/LU>

namespace mindstep::plant {

StandingController::StandingController(const dynamics::SimbodyRobot& robot,
                                       const Eigen::VectorXd& posture,
                                       const std::vector<std::string>& surfaces, double kp_max,
                                       double time_step)
    : robot_(robot), posture_(posture) {
  const int n = robot.num_joints();
  const int nv = robot.num_velocities();
  Eigen::MatrixXd M(nv, nv);
  robot.mass_matrix(M);
  const Eigen::MatrixXd Minv = M.inverse();
  kp_.resize(n);
  kd_.resize(n);
  const double h2 = time_step * time_step;
  for (int j = 0; j < n; ++j) {
    // The lightest the joint can be (everything else free): 1 / Minv_jj. The explicit PD must stay
    // inside the stability region for it: h*omega <= 0.3, h*kd/I <= 0.3.
    const double inertia = 1.0 / Minv(6 + j, 6 + j);
    kp_[j] = std::min(kp_max, 0.09 * inertia / h2);
    kd_[j] = std::min(2.0 * std::sqrt(kp_[j] * inertia), 0.3 * inertia / time_step);
  }
  for (const std::string& name : surfaces) {
    const robot::ContactSurface& s = robot.model().surface(name);
    links_.push_back(robot.link_index(s.frame));
    points_.push_back(s.pose.translation());
  }
  tau_ = Eigen::VectorXd::Zero(n);
  g_ = Eigen::VectorXd::Zero(nv);
  J_ = Eigen::MatrixXd::Zero(6, nv);
  Jc_ = Eigen::MatrixXd::Zero(6 * static_cast<int>(links_.size()), nv);
}

const Eigen::VectorXd& StandingController::torque(const dynamics::FloatingBaseState& state) {
  const int n = robot_.num_joints();
  robot_.gravity_forces(g_);
  for (std::size_t k = 0; k < links_.size(); ++k) {
    robot_.frame_jacobian(links_[k], points_[k], J_);
    Jc_.middleRows(6 * static_cast<int>(k), 6) = J_;
  }
  Eigen::VectorXd w = Eigen::VectorXd::Zero(Jc_.rows());
  if (!links_.empty()) {
    const Eigen::MatrixXd A = Jc_.leftCols(6).transpose();  // 6 x 6m
    const Eigen::Matrix<double, 6, 6> AAt = A * A.transpose();
    const Eigen::Matrix<double, 6, 1> y = AAt.ldlt().solve(g_.head<6>());
    w = A.transpose() * y;
  }
  tau_ = g_.tail(n) - Jc_.rightCols(n).transpose() * w;
  tau_ +=
      kp_.cwiseProduct(posture_ - state.joint_positions) - kd_.cwiseProduct(state.joint_velocities);
  return tau_;
}

}  // namespace mindstep::plant
