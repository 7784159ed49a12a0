#include "controller/constraints/torque_limits.h"

namespace mindstep::controller {

void TorqueLimits::assemble(const QpLayout& layout, const RobotDynamics& dynamics,
                            const Eigen::MatrixXd& generalized_forces, QpStorage& qp) const {
  const int n = layout.n;
  const int nw = layout.nw();
  auto C = qp.C.topLeftCorner(n, layout.nx());
  C.leftCols(layout.nv) = dynamics.M.bottomRows(n);
  C.rightCols(nw) = -generalized_forces.bottomLeftCorner(n, nw);
  qp.c_lower.head(n) = -tau_max_ - dynamics.h.tail(n);
  qp.c_upper.head(n) = tau_max_ - dynamics.h.tail(n);
}

}  // namespace mindstep::controller
