#include "plant/node/plant_state_codec.h"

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
  out.base_linear_velocity(
      {r.base_linear_velocity.x(), r.base_linear_velocity.y(), r.base_linear_velocity.z()});
  out.base_angular_velocity(
      {r.base_angular_velocity.x(), r.base_angular_velocity.y(), r.base_angular_velocity.z()});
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

}  // namespace mindstep::plant
