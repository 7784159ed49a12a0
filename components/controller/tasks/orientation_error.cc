#include "controller/tasks/orientation_error.h"

#include <Eigen/Geometry>

namespace mindstep::controller {

Eigen::Vector3d orientation_error(const Eigen::Matrix3d& target, const Eigen::Matrix3d& current) {
  const Eigen::AngleAxisd aa(target * current.transpose());
  return aa.angle() * aa.axis();
}

}  // namespace mindstep::controller
