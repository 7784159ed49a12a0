#pragma once
// The planner's output as the controller holds it: a sequence of contact states, each reached from
// the previous one by removing or adding exactly one contact, with one static posture per state.
// Field for field the IDL-free twin of mindstep::msg::ContactPlan (idl/ContactPlan.idl), so the
// node maps one onto the other without logic. File format: models/plans/README.md.

#include <Eigen/Geometry>
#include <filesystem>
#include <string>
#include <vector>

#include "robot/robot_model.h"
#include "robot/scene.h"

namespace mindstep::plans {

/// How a plan state is reached from the previous one (msg::TransitionType).
enum class TransitionType {
  Initial,        ///< the first state of a plan
  RemoveContact,  ///< FSM "Shift CoM"
  AddContact,     ///< FSM "Move contact link"
};

/// "initial", "remove" or "add" (the words of the plan file).
const char* transition_name(TransitionType type);

/// A robot surface placed on a scene surface: the robot surface centre at (x, y) in the scene
/// surface frame's x-y plane, its x axis turned by `yaw` about the scene normal, the two normals
/// opposite (as Scene::goal_robot_surface_pose).
struct ContactPlacement {
  std::string robot_surface;
  std::string scene_surface;
  double x = 0.0;    ///< m, scene surface frame
  double y = 0.0;    ///< m, scene surface frame
  double yaw = 0.0;  ///< rad, about the scene surface normal
};

/// One contact state and its statically stable posture.
struct PlanState {
  TransitionType transition = TransitionType::Initial;
  std::string moved_surface;  ///< robot surface added or removed ("" for the initial state)
  std::vector<ContactPlacement> contacts;
  Eigen::Vector3d base_position = Eigen::Vector3d::Zero();  ///< root link origin, world, m
  /// Root link orientation (root link -> world); the IDL stores it as w, x, y, z.
  Eigen::Quaterniond base_orientation = Eigen::Quaterniond::Identity();
  Eigen::VectorXd joint_position;                 ///< rad, in the robot's actuated-joint order
  Eigen::Vector3d com = Eigen::Vector3d::Zero();  ///< CoM of the posture, world, m

  /// Root link frame -> world.
  Eigen::Isometry3d base_pose() const;
  /// The placement of `robot_surface` in this state, nullptr when it is not in contact.
  const ContactPlacement* find_contact(const std::string& robot_surface) const;
};

struct ContactPlan {
  std::string plan_id;
  std::string robot;                     ///< RobotModel::name
  std::string scene;                     ///< Scene::name
  std::vector<std::string> joint_names;  ///< actuated joints, the order of joint_position
  std::vector<PlanState> states;
  bool complete = true;  ///< false: the goal was not reached, states hold a partial plan
  std::string report;    ///< planner's summary
};

/// World pose of the robot surface frame when `placement` holds (origin on the scene surface,
/// normal opposite to the scene surface's). Throws std::out_of_range on an unknown scene surface.
Eigen::Isometry3d placement_pose(const robot::Scene& scene, const ContactPlacement& placement);

/// Reads a plan file (models/plans/README.md). Strict: unknown or missing keys, wrong types,
/// non-finite numbers and unknown transition words are errors naming the file and the path
/// (e.g. "stair.yaml: states[2].contacts[0].xy (line 40): ..."). Does not check the plan against
/// a robot or scene: call validate_contact_plan.
ContactPlan load_contact_plan(const std::filesystem::path& file);

/// Writes a plan in the format load_contact_plan reads (numbers with full precision). Throws
/// std::runtime_error naming the file when it cannot be written.
void save_contact_plan(const ContactPlan& plan, const std::filesystem::path& file,
                       const std::string& header_comment = "");

/// Checks a plan against the robot and the scene it is meant for; throws std::invalid_argument
/// whose message starts with `origin` (a file name or "plan '<id>'") and names the state index and
/// field: robot/scene name mismatch, joint_names differing from the robot's actuated order, no
/// states, first state not INITIAL or its contacts differing from the scene's initial contacts,
/// a later INITIAL, unknown robot or scene surface, a robot surface twice in one state, a
/// placement outside its scene surface rectangle, a transition whose contact set does not differ
/// from the previous one by exactly the moved surface (the other placements unchanged), wrong
/// joint count, joint outside its limits, non-unit quaternion, non-finite values.
void validate_contact_plan(const ContactPlan& plan, const robot::RobotModel& robot,
                           const robot::Scene& scene, const std::string& origin = "");

}  // namespace mindstep::plans
