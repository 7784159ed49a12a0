#pragma once
// Forward kinematics by walking the URDF tree: world poses of all links for a floating-base pose
// and a joint vector, and the whole-body centre of mass. No Simbody: the renderer, the planner
// and tests use it without a dynamics engine.

#include <Eigen/Geometry>
#include <map>
#include <string>
#include <vector>

#include "robot/robot_model.h"

namespace mindstep::robot {

/// Constant description of the kinematic tree, built once from a RobotModel (Model/Data split:
/// the caller owns the output vector, sized once with num_links()).
class KinematicTree {
 public:
  explicit KinematicTree(const RobotModel& model);

  std::size_t num_links() const { return links_.size(); }
  std::size_t num_actuated() const { return num_actuated_; }
  /// Links in topological order (root first, parents before children); poses use this order.
  const std::vector<std::string>& link_names() const { return names_; }
  /// Index of a link in link_names(); throws std::out_of_range naming it when absent.
  std::size_t link_index(const std::string& link) const;
  /// Link mass, kg (0 for links without <inertial>).
  double link_mass(std::size_t link) const { return links_[link].mass; }
  /// Link centre of mass in the link frame, m.
  const Eigen::Vector3d& link_com(std::size_t link) const { return links_[link].com; }
  double total_mass() const { return total_mass_; }

  /// World poses (link frame -> world) of every link, in link_names() order.
  /// base_pose: root link frame -> world. q: actuated joints (rad / m) in the model's
  /// actuated_joints order; mimic joints follow their source. Hot path (planner inner loop,
  /// renderer): no allocation; `world_from_link` must already have num_links() elements.
  /// Throws std::invalid_argument when q or world_from_link have the wrong size.
  void forward(const Eigen::Isometry3d& base_pose, const Eigen::Ref<const Eigen::VectorXd>& q,
               std::vector<Eigen::Isometry3d>& world_from_link) const;

  /// Whole-body centre of mass in world (m) from poses computed by forward(). No allocation.
  Eigen::Vector3d center_of_mass(const std::vector<Eigen::Isometry3d>& world_from_link) const;

  /// A joint map (actuated joint name -> value) as a vector in actuated order; joints absent
  /// from the map are 0. Throws std::invalid_argument on a name that is not an actuated joint.
  Eigen::VectorXd joint_vector(const std::map<std::string, double>& joints) const;

 private:
  struct Link {
    int parent = -1;  // index in links_, -1 for the root
    JointInfo::Type type = JointInfo::Type::Fixed;
    Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
    Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
    int q_index = -1;  // actuated index driving the joint (itself or the mimicked joint)
    double multiplier = 1.0;
    double offset = 0.0;
    double mass = 0.0;
    Eigen::Vector3d com = Eigen::Vector3d::Zero();
  };
  std::vector<Link> links_;
  std::vector<std::string> names_;
  std::vector<std::string> actuated_;
  std::size_t num_actuated_ = 0;
  double total_mass_ = 0.0;
};

/// Convenience (allocates): link name -> world pose for a base pose and a joint map.
std::map<std::string, Eigen::Isometry3d> link_poses(const RobotModel& model,
                                                    const Eigen::Isometry3d& base_pose,
                                                    const std::map<std::string, double>& joints);

/// World pose of a robot surface frame given the world pose of its link.
inline Eigen::Isometry3d surface_in_world(const ContactSurface& surface,
                                          const Eigen::Isometry3d& world_from_link) {
  return world_from_link * surface.pose;
}

}  // namespace mindstep::robot
