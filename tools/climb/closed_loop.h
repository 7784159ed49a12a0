#pragma once
// In-process closed loop of the whole-body controller with the Simbody plant, one 1-kHz
// controller tick per plant step (lockstep), or with ticks withheld to emulate a controller that
// answers late (RealTimeDisturbance): the harness of the closed-loop tests and of mindstep-climb.
// The DDS processes do the same over topics.

#include <Eigen/Core>
#include <filesystem>
#include <string>

#include "controller/whole_body_controller.h"
#include "plan/contact_plan.h"
#include "plant/plant_simulation.h"
#include "robot/robot_model.h"
#include "robot/scene.h"

namespace mindstep::climb {

struct ClosedLoop {
  /// HRP-2 (`models_dir`/hrp2/robot.yaml) in `models_dir`/scenes/<scene_name>.yaml, executing
  /// `plan`. Throws what the loaders and the controller throw for bad files or a bad plan.
  ClosedLoop(const std::filesystem::path& models_dir, const std::string& scene_name,
             const plans::ContactPlan& plan,
             const controller::WholeBodyControllerConfig& config = {},
             const plant::PlantConfig& plant_config = {});

  /// One control tick on the current plant state, then one plant step with its torque.
  /// `command`: c_t delivered this tick (0: none). Returns the plant step's status.
  plant::StepStatus step(int command = 0);
  /// One plant step without a control tick: the plant holds the last torque it was given, as a
  /// real-time plant does when the controller's answer misses its step.
  plant::StepStatus hold();

  robot::RobotModel robot;
  robot::Scene scene;
  plans::ContactPlan plan;
  plant::PlantSimulation sim;
  controller::WholeBodyController controller;
  controller::WholeBodyControllerInput in;
  controller::WholeBodyControllerOutput out;

  // Statistics over the run.
  int failures = 0;               ///< ticks whose status was not kOk
  int relaxed = 0;                ///< ticks solved without the collision dampers
  int softened = 0;               ///< ticks solved with the dampers' separation demands dropped
  int held = 0;                   ///< plant steps without a control tick (hold())
  double max_tilt = 0.0;          ///< rad, base z axis to vertical
  double max_penetration = 0.0;   ///< m, deepest robot surface into the scene
  double max_moving_error = 0.0;  ///< m, moving link to its shaped target
  int max_iterations = 0;
  double max_tick_time = 0.0;  ///< s

 private:
  plant::StepStatus advance(const Eigen::VectorXd& torque);
};

/// World pose of a robot surface at the plant's current state.
Eigen::Isometry3d surface_pose(const plant::PlantSimulation& sim, const robot::RobotModel& robot,
                               const std::string& surface);

}  // namespace mindstep::climb
