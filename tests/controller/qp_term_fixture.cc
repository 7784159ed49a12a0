#include "qp_term_fixture.h"

#include "support/shared_data.h"

namespace mindstep::controller::test {

QpTermFixture::QpTermFixture(const std::string& scene_name, unsigned seed, double velocity_sigma)
    : robot(robot::load_robot(mindstep::test::source_dir() / "models/hrp2/robot.yaml")),
      scene(robot::load_scene(
          mindstep::test::source_dir() / "models/scenes" / (scene_name + ".yaml"), robot)),
      model(robot),
      state(dynamics::FloatingBaseState::zero(
          static_cast<Eigen::Index>(robot.actuated_joints.size()))),
      dynamics(model.num_velocities()),
      rng(seed) {
  state.base_position = scene.base_pose.translation();
  state.base_orientation = Eigen::Quaterniond(scene.base_pose.linear());
  state.joint_positions = robot.half_sitting_vector();
  for (const auto& [joint, value] : scene.posture) {
    state.joint_positions[static_cast<Eigen::Index>(robot.actuated_index(joint))] = value;
  }
  if (seed != 0) {
    std::normal_distribution<double> v(0.0, velocity_sigma);
    for (int i = 0; i < 3; ++i) {
      state.base_linear_velocity[i] = v(rng);
      state.base_angular_velocity[i] = v(rng);
    }
    for (Eigen::Index j = 0; j < state.joint_velocities.size(); ++j)
      state.joint_velocities[j] = v(rng);
  }
  set(state);
}

int QpTermFixture::robot_surface(const std::string& name) const {
  for (std::size_t i = 0; i < robot.surfaces.size(); ++i) {
    if (robot.surfaces[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

int QpTermFixture::scene_surface(const std::string& name) const {
  for (std::size_t i = 0; i < scene.surfaces.size(); ++i) {
    if (scene.surfaces[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

std::vector<ActiveContact> QpTermFixture::initial_contacts() const {
  std::vector<ActiveContact> contacts;
  for (const robot::InitialContact& c : scene.initial_contacts) {
    ActiveContact a;
    a.robot_surface = robot_surface(c.robot_surface);
    a.scene_surface = scene_surface(c.scene_surface);
    contacts.push_back(a);
  }
  return contacts;
}

void QpTermFixture::set(const dynamics::FloatingBaseState& s) {
  state = s;
  model.set_state(state);
  dynamics.update(model, state);
}

Eigen::Isometry3d QpTermFixture::surface_pose(int surface) const {
  const robot::ContactSurface& s = robot.surfaces[static_cast<std::size_t>(surface)];
  return model.link_pose(model.link_index(s.frame)) * s.pose;
}

}  // namespace mindstep::controller::test
