#pragma once
// Contact states of the multi-contact planner (paper §3): a set of contacts, each a robot surface
// placed on a scene surface, and the two transitions between them (add one contact, remove one).

#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "planner/posture_generator.h"
#include "robot/robot_model.h"
#include "robot/scene.h"

namespace mindstep::planner {

enum class TransitionKind { Initial, Remove, Add };

/// A set of contacts, at most one per robot surface, kept in the order they were made (so that a
/// plan lists the contacts that stay in place first, as the controller's plan files do).
struct ContactState {
  std::vector<Contact> contacts;

  /// The contact of `robot_surface`, nullptr when that surface is free.
  const Contact* find(const std::string& robot_surface) const;
  /// This state plus `contact`; throws std::invalid_argument when its robot surface is in use.
  ContactState with(const Contact& contact) const;
  /// This state minus the contact of `robot_surface`; throws std::invalid_argument when absent.
  ContactState without(const std::string& robot_surface) const;
  /// Identity of the state for duplicate detection: the contacts sorted by robot surface, their
  /// placements rounded to `resolution` (m; yaw to resolution rad).
  std::string key(double resolution = 1e-3) const;
};

/// Placement of a robot surface on a scene surface from the world pose of the robot surface frame
/// (the inverse of Scene::goal_robot_surface_pose for a surface lying on the scene surface):
/// position of its origin in the scene surface frame's x-y plane and yaw of its x axis about the
/// scene normal.
Contact placement_from_pose(const robot::Scene& scene, const std::string& robot_surface,
                            const std::string& scene_surface,
                            const Eigen::Isometry3d& robot_surface_in_world);

/// The scene's initial contact state: placements from the forward kinematics of `posture`.
ContactState initial_state(const robot::RobotModel& model, const robot::Scene& scene,
                           const robot::KinematicTree& tree, const Posture& posture);

/// Checks a contact state against the robot and the scene: known surfaces, no robot surface
/// twice, finite placements inside the scene surface rectangle (a NaN coordinate or yaw is
/// allowed when `allow_any` — a goal "anywhere on the surface"). Throws std::invalid_argument
/// starting with `what` and naming the contact and the value.
void check_state(const ContactState& state, const robot::RobotModel& model,
                 const robot::Scene& scene, const std::string& what, bool allow_any = false);

}  // namespace mindstep::planner
