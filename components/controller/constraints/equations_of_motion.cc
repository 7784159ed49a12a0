#include "controller/constraints/equations_of_motion.h"

namespace mindstep::controller {

void EquationsOfMotion::assemble_base_rows(const QpLayout& layout, const RobotDynamics& dynamics,
                                           const Eigen::MatrixXd& generalized_forces,
                                           QpStorage& qp) {
  const int nv = layout.nv;
  const int nw = layout.nw();
  qp.A_eq.topLeftCorner(6, nv) = dynamics.M.topRows(6);
  qp.A_eq.block(0, nv, 6, nw) = -generalized_forces.topLeftCorner(6, nw);
  qp.b_eq.head<6>() = -dynamics.h.head<6>();
}

void EquationsOfMotion::joint_torques(const QpLayout& layout, const RobotDynamics& dynamics,
                                      const Eigen::MatrixXd& generalized_forces,
                                      const Eigen::Ref<const Eigen::VectorXd>& x,
                                      Eigen::VectorXd& torque) {
  const int n = layout.n;
  const int nw = layout.nw();
  const auto nudot = x.head(layout.nv);
  const auto w = x.tail(nw);
  torque.noalias() = dynamics.M.bottomRows(n) * nudot;
  torque += dynamics.h.tail(n);
  torque.noalias() -= generalized_forces.bottomLeftCorner(n, nw) * w;
}

}  // namespace mindstep::controller
