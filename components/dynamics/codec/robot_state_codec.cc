#include "dynamics/codec/robot_state_codec.h"

#include <cmath>

namespace mindstep::dynamics {

namespace {
template <typename A>
bool finite(const A& a) {
  for (double v : a)
    if (!std::isfinite(v)) return false;
  return true;
}
}  // namespace

bool from_message(const msg::RobotState& in, std::size_t joints, FloatingBaseState& out,
                  std::string& error) {
  if (in.joint_position().size() != joints || in.joint_velocity().size() != joints) {
    error = "RobotState has " + std::to_string(in.joint_position().size()) +
            " joint positions and " + std::to_string(in.joint_velocity().size()) +
            " velocities, the model " + std::to_string(joints);
    return false;
  }
  if (!finite(in.base_position()) || !finite(in.base_orientation()) ||
      !finite(in.base_linear_velocity()) || !finite(in.base_angular_velocity()) ||
      !finite(in.joint_position()) || !finite(in.joint_velocity())) {
    error = "RobotState step " + std::to_string(in.step()) + " holds a non-finite value";
    return false;
  }
  const auto& p = in.base_position();
  const auto& q = in.base_orientation();
  out.base_position = Eigen::Vector3d(p[0], p[1], p[2]);
  out.base_orientation = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized();
  out.base_linear_velocity = Eigen::Vector3d(
      in.base_linear_velocity()[0], in.base_linear_velocity()[1], in.base_linear_velocity()[2]);
  out.base_angular_velocity = Eigen::Vector3d(
      in.base_angular_velocity()[0], in.base_angular_velocity()[1], in.base_angular_velocity()[2]);
  out.joint_positions.resize(static_cast<Eigen::Index>(joints));
  out.joint_velocities.resize(static_cast<Eigen::Index>(joints));
  for (std::size_t j = 0; j < joints; ++j) {
    out.joint_positions[static_cast<Eigen::Index>(j)] = in.joint_position()[j];
    out.joint_velocities[static_cast<Eigen::Index>(j)] = in.joint_velocity()[j];
  }
  return true;
}

bool torques_from_message(const msg::JointTorques& in, Eigen::VectorXd& tau, std::string& error) {
  if (in.torque().size() != static_cast<std::size_t>(tau.size())) {
    error = "JointTorques has " + std::to_string(in.torque().size()) + " torques, the model " +
            std::to_string(tau.size()) + " joints";
    return false;
  }
  if (!finite(in.torque())) {
    error = "JointTorques answering step " + std::to_string(in.answers_step()) +
            " holds a non-finite torque";
    return false;
  }
  for (std::size_t j = 0; j < in.torque().size(); ++j)
    tau[static_cast<Eigen::Index>(j)] = in.torque()[j];
  return true;
}

}  // namespace mindstep::dynamics
