#pragma once
// A robot standing on a scene, with a seeded random velocity, for the unit tests of the
// whole-body QP's tasks and constraint assemblers (tests/controller/*_task_test.cc and the
// constraint tests): the controller's model at that state and the dynamics the terms read.

#include <Eigen/Core>
#include <random>
#include <string>

#include "controller/fsm.h"
#include "controller/whole_body_qp_problem.h"
#include "dynamics/floating_base_state.h"
#include "dynamics/simbody_robot.h"
#include "robot/robot_model.h"
#include "robot/scene.h"

namespace mindstep::controller::test {

struct QpTermFixture {
  /// HRP-2 on models/scenes/<scene>.yaml in its initial posture; joint and base velocities drawn
  /// from N(0, velocity_sigma²) with generator seed `seed` (0: at rest).
  explicit QpTermFixture(const std::string& scene_name = "flat_ground", unsigned seed = 7,
                         double velocity_sigma = 0.3);

  int robot_surface(const std::string& name) const;
  int scene_surface(const std::string& name) const;
  /// The scene's initial contacts as active contacts.
  std::vector<ActiveContact> initial_contacts() const;
  /// Sets the model and the dynamics to `s`.
  void set(const dynamics::FloatingBaseState& s);
  /// World pose of a robot surface at the model's state.
  Eigen::Isometry3d surface_pose(int surface) const;

  robot::RobotModel robot;
  robot::Scene scene;
  dynamics::SimbodyRobot model;
  dynamics::FloatingBaseState state;
  RobotDynamics dynamics;
  std::mt19937 rng;
};

}  // namespace mindstep::controller::test
