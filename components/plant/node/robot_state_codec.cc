#include "plant/node/robot_state_codec.h"

#include <cmath>

namespace mindstep::plant {

void to_message(const PlantState& s, const std::string& robot_id, msg::RobotState& out) {
  out.robot_id(robot_id);
  out.step(s.step);
  out.source_time_ns(static_cast<std::int64_t>(std::llround(s.time * 1e9)));
  const auto& r = s.robot;
  out.base_position({r.base_position.x(), r.base_position.y(), r.base_position.z()});
  out.base_orientation({r.base_orientation.w(), r.base_orientation.x(), r.base_orientation.y(),
                        r.base_orientation.z()});
  out.base_linear_velocity({r.base_linear_velocity.x(), r.base_linear_velocity.y(), r.base_linear_velocity.z()});
  out.base_angular_velocity({r.base_angular_velocity.x(), r.base_angular_velocity.y(), r.base_angular_velocity.z()});
  const auto n = static_cast<std::size_t>(r.joint_positions.size());
  out.joint_position().resize(n);
  out.joint_velocity().resize(n);
  for (std::size_t j = 0; j < n; ++j) {
    out.joint_position()[j] = r.joint_positions[static_cast<Eigen::Index>(j)];
    out.joint_velocity()[j] = r.joint_velocities[static_cast<Eigen::Index>(j)];
  }
  out.contacts().resize(s.contacts.size());
  for (std::size_t k = 0; k < s.contacts.size(); ++k) {
    auto& w = out.contacts()[k];
    const auto& c = s.contacts[k];
    w.surface(c.name);
    w.in_contact(c.in_contact);
    w.force({c.force.x(), c.force.y(), c.force.z()});
    w.torque({c.torque.x(), c.torque.y(), c.torque.z()});
  }
}

namespace {
template <typename A>
bool finite(const A& a) {
  for (double v : a) if (!std::isfinite(v)) return false;
  return true;
}
}  // namespace

bool from_message(const msg::RobotState& in, std::size_t joints, FloatingBaseState& out, std::string& error) {
  if (in.joint_position().size() != joints || in.joint_velocity().size() != joints) {
    error = "RobotState has " + std::to_string(in.joint_position().size()) + " joint positions and " +
            std::to_string(in.joint_velocity().size()) + " velocities, the model " + std::to_string(joints);
    return false;
  }
  if (!finite(in.base_position()) || !finite(in.base_orientation()) || !finite(in.base_linear_velocity()) ||
      !finite(in.base_angular_velocity()) || !finite(in.joint_position()) || !finite(in.joint_velocity())) {
    error = "RobotState step " + std::to_string(in.step()) + " holds a non-finite value";
    return false;
  }
  const auto& p = in.base_position();
  const auto& q = in.base_orientation();
  out.base_position = Eigen::Vector3d(p[0], p[1], p[2]);
  out.base_orientation = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized();
  out.base_linear_velocity = Eigen::Vector3d(in.base_linear_velocity()[0], in.base_linear_velocity()[1], in.base_linear_velocity()[2]);
  out.base_angular_velocity = Eigen::Vector3d(in.base_angular_velocity()[0], in.base_angular_velocity()[1], in.base_angular_velocity()[2]);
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
    error = "JointTorques answering step " + std::to_string(in.answers_step()) + " holds a non-finite torque";
    return false;
  }
  for (std::size_t j = 0; j < in.torque().size(); ++j) tau[static_cast<Eigen::Index>(j)] = in.torque()[j];
  return true;
}

}  // namespace mindstep::plant
