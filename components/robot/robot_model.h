#pragma once
// The robot as every component sees it: the URDF (parsed by urdfdom) plus the contact surfaces,
// the half-sitting posture and the self-collision pairs of the robot manifest. This is the single
// source of truth about the robot; no component hard-codes anything about it.

#include <urdf_model/model.h>

#include <Eigen/Geometry>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "robot/contact_surface.h"
#include "robot/urdf_validation.h"

namespace mindstep::robot {

/// A URDF <mimic>: q = multiplier * q[joint] + offset.
struct Mimic {
  std::string joint;
  double multiplier = 1.0;
  double offset = 0.0;  ///< rad (or m for prismatic joints)
};

/// One URDF joint, in the conventions of the URDF: the child link frame equals the joint frame,
/// `origin` is the joint frame in the parent link frame at q = 0 and `axis` is expressed in the
/// joint frame (unit vector).
struct JointInfo {
  enum class Type { Revolute, Continuous, Prismatic, Fixed };
  std::string name;
  std::string parent_link, child_link;
  Type type = Type::Fixed;
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
  double lower = 0.0, upper = 0.0;  ///< rad or m (continuous joints: -inf, +inf)
  double effort = 0.0;              ///< N·m or N
  double velocity = 0.0;            ///< rad/s or m/s
  double damping = 0.0;             ///< N·m·s/rad
  double friction = 0.0;            ///< N·m (Coulomb)
  std::optional<Mimic> mimic;
};

struct RobotModel {
  std::string name;
  std::filesystem::path urdf_path;
  std::shared_ptr<const urdf::ModelInterface> urdf;
  /// Every URDF joint in document order (fixed and mimic joints included).
  std::vector<JointInfo> joints;
  /// Independent (non-mimic, non-fixed) joints in URDF document order: the order of q, u and
  /// torques on every topic.
  std::vector<std::string> actuated_joints;
  std::vector<ContactSurface> surfaces;  ///< robot surfaces, `frame` = link name
  /// Half-sitting posture: actuated joint name -> rad (empty when the robot has no manifest).
  std::map<std::string, double> half_sitting;
  /// Height of the root link origin above the floor in half-sitting, m (0 without a manifest).
  double half_sitting_base_height = 0.0;
  /// Link pairs to check for self-collision by planner and controller.
  std::vector<std::pair<std::string, std::string>> self_collision_pairs;

  /// Sum of the link masses, kg.
  double total_mass() const;
  /// Name of the URDF root link (the floating base).
  const std::string& root_link() const;
  bool has_link(const std::string& link) const;
  /// The joint named `name`; throws std::out_of_range naming it when absent.
  const JointInfo& joint(const std::string& name) const;
  /// Index of `name` in actuated_joints; throws std::out_of_range when it is not actuated.
  std::size_t actuated_index(const std::string& name) const;
  /// The robot surface named `name`; throws std::out_of_range when absent.
  const ContactSurface& surface(const std::string& name) const;
  /// Half-sitting as a vector in actuated_joints order (joints absent from the map: 0).
  Eigen::VectorXd half_sitting_vector() const;
};

/// A urdfdom pose as an Eigen isometry (child frame -> parent frame).
Eigen::Isometry3d pose_from_urdf(const urdf::Pose& pose);

/// Loads a robot manifest (YAML: name, urdf, repair_inertia (bool, default false: see
/// UrdfOptions), surfaces, half_sitting {base_height, joints}, self_collision_pairs; file names
/// relative to the manifest). Throws std::runtime_error naming
/// the file and element on any problem (missing file, unknown key, unknown joint or link, joint
/// value outside its limits, ...).
RobotModel load_robot(const std::filesystem::path& manifest_yaml);

/// Loads a bare URDF (e.g. a third-party robot without a manifest) with optional surfaces.
/// Strict: everything validate_urdf rejects (bad masses and inertias, joint cycles, unreachable
/// links, missing meshes, non-positive primitive sizes, ...), revolute/prismatic joints without
/// <limit> (or with lower >= upper), floating/planar joints, mimic joints naming an unknown or a
/// mimic joint, surfaces on unknown links or with non-positive half sizes are errors naming the
/// file and the element.
RobotModel load_robot_urdf(const std::filesystem::path& urdf,
                           std::vector<ContactSurface> surfaces = {},
                           const UrdfOptions& options = {});

}  // namespace mindstep::robot
