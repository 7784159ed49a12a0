#pragma once
// The robot's world: fixed box bodies (floor, stairs, handrail), the contact surfaces they offer,
// the robot's initial state and, optionally, the goal contact state the planner must reach.

#include <Eigen/Geometry>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "robot/contact_surface.h"
#include "robot/robot_model.h"

namespace mindstep::robot {

/// A fixed box (world frame: z up, x forward from the robot's initial heading, y left).
struct SceneBody {
  std::string name;
  Eigen::Vector3d half_extents = Eigen::Vector3d::Zero();  ///< m, along the body frame axes
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  ///< body frame (box centre) -> world
  Eigen::Vector3d rgb = Eigen::Vector3d::Constant(0.7);    ///< rendering colour, each in [0, 1]
};

/// A robot surface in contact with a scene surface.
struct InitialContact {
  std::string robot_surface;
  std::string scene_surface;
};

/// A contact of the goal state: the robot surface lies on the scene surface with its centre at
/// `position` (m, in the scene surface's x-y plane) and its x axis turned by `yaw` (rad, about the
/// scene surface normal) from the scene surface's x axis.
struct GoalContact {
  std::string robot_surface;
  std::string scene_surface;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  double yaw = 0.0;
};

struct Scene {
  std::string name;
  std::vector<SceneBody> bodies;
  std::vector<ContactSurface> surfaces;  ///< scene surfaces, `frame` = body name
  /// Initial root-link pose (root link frame -> world).
  Eigen::Isometry3d base_pose = Eigen::Isometry3d::Identity();
  /// Initial posture: every actuated joint -> rad ("half_sitting" resolved from the robot).
  std::map<std::string, double> posture;
  std::vector<InitialContact> initial_contacts;
  std::vector<GoalContact> goal_contacts;  ///< empty when the scene names no goal

  /// The body named `name`; throws std::out_of_range when absent.
  const SceneBody& body(const std::string& name) const;
  /// The scene surface named `name`; throws std::out_of_range when absent.
  const ContactSurface& surface(const std::string& name) const;
  /// World pose of a scene surface frame (body pose * surface pose).
  Eigen::Isometry3d surface_in_world(const std::string& name) const;
  /// World pose of the robot surface frame when the goal contact holds: origin on the scene
  /// surface at `position`, normal opposite to the scene surface's normal.
  Eigen::Isometry3d goal_robot_surface_pose(const GoalContact& contact) const;
};

/// Loads a scene file (see models/FORMAT.md). Strict: unknown keys, duplicate names, a surface on
/// an unknown body, unknown robot surfaces or joints, non-positive sizes or friction, joint values
/// outside their limits are errors naming the file and the element. Posture "half_sitting" is
/// taken from the robot (which must then have one).
Scene load_scene(const std::filesystem::path& scene_yaml, const RobotModel& robot);

}  // namespace mindstep::robot
