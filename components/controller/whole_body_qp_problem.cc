#include "controller/whole_body_qp_problem.h"

namespace mindstep::controller {

RobotDynamics::RobotDynamics(int nv)
    : M(Eigen::MatrixXd::Zero(nv, nv)),
      h(Eigen::VectorXd::Zero(nv)),
      nu(Eigen::VectorXd::Zero(nv)) {}

void RobotDynamics::update(const dynamics::SimbodyRobot& robot,
                           const dynamics::FloatingBaseState& s) {
  model = &robot;
  state = &s;
  robot.mass_matrix(M);
  robot.bias_forces(h);
  s.generalized_velocity(nu);
}

QpStorage::QpStorage(int max_variables, int max_equalities, int max_inequalities)
    : H(Eigen::MatrixXd::Zero(max_variables, max_variables)),
      A_eq(Eigen::MatrixXd::Zero(max_equalities, max_variables)),
      C(Eigen::MatrixXd::Zero(max_inequalities, max_variables)),
      g(Eigen::VectorXd::Zero(max_variables)),
      b_eq(Eigen::VectorXd::Zero(max_equalities)),
      c_lower(Eigen::VectorXd::Zero(max_inequalities)),
      c_upper(Eigen::VectorXd::Zero(max_inequalities)),
      x_lower(Eigen::VectorXd::Zero(max_variables)),
      x_upper(Eigen::VectorXd::Zero(max_variables)) {}

void QpStorage::reset(const QpLayout& layout) {
  const int nx = layout.nx();
  H.topLeftCorner(nx, nx).setZero();
  g.head(nx).setZero();
  A_eq.topLeftCorner(layout.num_equalities(), nx).setZero();
}

}  // namespace mindstep::controller
