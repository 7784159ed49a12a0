#include "controller/constraints/joint_limit_dampers.h"

#include <algorithm>
#include <limits>
#include <utility>

namespace mindstep::controller {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

JointLimitDampers::JointLimitDampers(Eigen::VectorXd lower, Eigen::VectorXd upper,
                                     const JointLimitDamperParameters& params)
    : lower_(std::move(lower)), upper_(std::move(upper)), params_(params) {}

void JointLimitDampers::assemble_bounds(const QpLayout& layout,
                                        const dynamics::FloatingBaseState& state,
                                        QpStorage& qp) const {
  qp.x_lower.head<6>().setConstant(-kInf);
  qp.x_upper.head<6>().setConstant(kInf);
  const double dt = params_.time_step;
  const double di = params_.influence_distance;
  const double ds = params_.safety_distance;
  const double xi = params_.gain;
  const double amax = params_.max_acceleration;
  for (int j = 0; j < layout.n; ++j) {
    const double q = state.joint_positions[j];
    const double qd = state.joint_velocities[j];
    double lo = -kInf;
    double hi = kInf;
    const double d_low = q - lower_[j];
    if (d_low < di) lo = std::clamp((-xi * (d_low - ds) / (di - ds) - qd) / dt, -amax, amax);
    const double d_up = upper_[j] - q;
    if (d_up < di) hi = std::clamp((xi * (d_up - ds) / (di - ds) - qd) / dt, -amax, amax);
    if (lo > hi) lo = hi = 0.5 * (lo + hi);  // joint range narrower than 2 d_s
    qp.x_lower[6 + j] = lo;
    qp.x_upper[6 + j] = hi;
  }
}

}  // namespace mindstep::controller
