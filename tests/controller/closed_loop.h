#pragma once
// In-process closed loop of the controller with the Simbody plant, one 1-kHz tick per plant step:
// the harness of the stair-climb, way-point and push tests (the DDS processes do the same over
// topics).

#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

#include "controller/whole_body_controller.h"
#include "plan/contact_plan.h"
#include "plant/plant_simulation.h"
#include "robot/robot_model.h"
#include "robot/scene.h"

namespace mindstep::controller::test {

struct ClosedLoop {
  ClosedLoop(const std::string& scene_name, const std::string& plan_file,
             const WholeBodyControllerConfig& config = {});
  /// The same on a plan made in memory (e.g. by the planner).
  ClosedLoop(const std::string& scene_name, const plans::ContactPlan& plan,
             const WholeBodyControllerConfig& config = {});

  /// One control tick and one plant step. `command`: c_t to deliver this tick (0: none).
  void step(int command = 0);

  robot::RobotModel robot;
  robot::Scene scene;
  plans::ContactPlan plan;
  plant::PlantSimulation sim;
  WholeBodyController controller;
  WholeBodyControllerInput in;
  WholeBodyControllerOutput out;

  // Statistics over the run.
  int failures = 0;               ///< ticks whose status was not kOk
  int relaxed = 0;                ///< ticks solved without the collision dampers
  double max_tilt = 0.0;          ///< rad, base z axis to vertical
  double max_penetration = 0.0;   ///< m, deepest robot surface into the scene
  double max_moving_error = 0.0;  ///< m, moving link to its shaped target
  int max_iterations = 0;
  double max_tick_time = 0.0;  ///< s
};

/// World pose of a robot surface at the plant's current state.
Eigen::Isometry3d surface_pose(const plant::PlantSimulation& sim, const robot::RobotModel& robot,
                               const std::string& surface);

}  // namespace mindstep::controller::test
