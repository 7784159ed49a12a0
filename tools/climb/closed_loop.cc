#include "climb/closed_loop.h"

#include <algorithm>
#include <cmath>

namespace mindstep::climb {

ClosedLoop::ClosedLoop(const std::filesystem::path& models_dir, const std::string& scene_name,
                       const plans::ContactPlan& contact_plan,
                       const controller::WholeBodyControllerConfig& config,
                       const plant::PlantConfig& plant_config)
    : robot(robot::load_robot(models_dir / "hrp2/robot.yaml")),
      scene(robot::load_scene(models_dir / "scenes" / (scene_name + ".yaml"), robot)),
      plan(contact_plan),
      sim(robot, scene, plant_config),
      controller(plan, robot, scene, config),
      in(robot),
      out(controller.make_output()) {}

plant::StepStatus ClosedLoop::step(int command) {
  const plant::PlantState& s = sim.state();
  in.time = s.time;
  in.state = s.robot;
  for (std::size_t i = 0; i < s.contacts.size(); ++i) in.surface_force[i] = s.contacts[i].force;
  in.has_command = command != 0;
  in.command = command;
  controller.update(in, out);
  if (out.status != controller::ControllerStatus::kOk) ++failures;
  if (out.qp.dampers_relaxed) ++relaxed;
  if (out.qp.dampers_softened) ++softened;
  max_iterations = std::max(max_iterations, out.qp.iterations);
  max_tick_time = std::max(max_tick_time, out.tick_time);
  if (out.fsm.moving_surface >= 0) {
    max_moving_error = std::max(max_moving_error, out.qp.moving_position_error);
  }
  return advance(out.qp.torque);
}

plant::StepStatus ClosedLoop::hold() {
  ++held;
  return advance(out.qp.torque);
}

plant::StepStatus ClosedLoop::advance(const Eigen::VectorXd& torque) {
  const plant::StepStatus status = sim.step(torque);
  const Eigen::Vector3d up = sim.state().robot.base_orientation * Eigen::Vector3d::UnitZ();
  max_tilt = std::max(max_tilt, std::acos(std::clamp(up.z(), -1.0, 1.0)));
  for (const plant::SurfaceContactState& c : sim.state().contacts) {
    max_penetration = std::max(max_penetration, c.max_penetration);
  }
  return status;
}

Eigen::Isometry3d surface_pose(const plant::PlantSimulation& sim, const robot::RobotModel& robot,
                               const std::string& surface) {
  const robot::ContactSurface& s = robot.surface(surface);
  const dynamics::SimbodyRobot& model = sim.robot();
  return model.link_pose(model.link_index(s.frame)) * s.pose;
}

}  // namespace mindstep::climb
