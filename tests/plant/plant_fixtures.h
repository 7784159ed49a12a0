#pragma once
// Shared helpers of the plant tests: the robots (project HRP-2 model, third-party JVRC-1), scenes
// built in code, random states, and a standing controller (PD + static gravity compensation with
// the contact wrenches distributed over the soles) written on top of SimbodyRobot's queries.

#include <Eigen/Core>
#include <filesystem>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "dynamics/simbody_robot.h"
#include "plant/plant_simulation.h"
#include "plant/standing_controller.h"
#include "robot/robot_model.h"
#include "robot/scene.h"

namespace mindstep::plant::test {

/// models/hrp2/robot.yaml of the repository.
robot::RobotModel hrp2_model();
/// models/scenes/<name>.yaml loaded for the HRP-2 model.
robot::Scene hrp2_scene(const robot::RobotModel& model, const std::string& name);

/// The JVRC-1 URDF of the shared folder with its two sole surfaces read from the rsdf files
/// ("LeftSole", "RightSole"); empty when the shared folder is absent.
std::optional<robot::RobotModel> jvrc1_model();
/// A JVRC-1 standing posture (knees bent, arms down), joint name -> rad.
std::map<std::string, double> jvrc1_posture();

/// A 10 x 10 m floor (top at z = 0, friction mu), the base at `base` and the given posture, with
/// the listed robot surfaces as initial contacts on the floor top "floor_top".
robot::Scene flat_scene(const Eigen::Isometry3d& base, const std::map<std::string, double>& posture,
                        const std::vector<std::string>& contacts, double mu = 0.7);
/// A scene without bodies (free-floating tests).
robot::Scene empty_scene(const Eigen::Isometry3d& base,
                         const std::map<std::string, double>& posture);

/// A random state: joints uniform within their limits shrunk by `margin` (rad), random base pose
/// and velocities uniform in [-vmax, vmax].
dynamics::FloatingBaseState random_state(const dynamics::SimbodyRobot& robot, std::mt19937& rng,
                                         double vmax, double margin = 0.1);

using ::mindstep::plant::StandingController;

}  // namespace mindstep::plant::test
