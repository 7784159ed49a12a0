#include "planner/friction_cone.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace mindstep::planner {

std::array<Eigen::Vector3d, 4> friction_pyramid(const Eigen::Isometry3d& scene_surface_in_world,
                                                double mu) {
  if (!(mu > 0.0)) {
    throw std::invalid_argument("friction_pyramid: friction coefficient must be > 0, got " +
                                std::to_string(mu));
  }
  const Eigen::Matrix3d r = scene_surface_in_world.linear();
  const Eigen::Vector3d n = r.col(2), tx = r.col(0), ty = r.col(1);
  return {(n + mu * tx).normalized(), (n - mu * tx).normalized(), (n + mu * ty).normalized(),
          (n - mu * ty).normalized()};
}

double friction_cone_violation(const Eigen::Vector3d& force, const Eigen::Vector3d& normal,
                               double mu) {
  const double fn = force.dot(normal);
  const double ft = (force - fn * normal).norm();
  return std::max({ft - mu * fn, -fn, 0.0});
}

}  // namespace mindstep::planner
