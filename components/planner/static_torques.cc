#include "planner/static_torques.h"

#include <stdexcept>
#include <string>

namespace mindstep::planner {

StaticTorques::StaticTorques(const robot::RobotModel& model, const robot::KinematicTree& tree,
                             const Eigen::Vector3d& gravity)
    : tree_(tree),
      gravity_(gravity),
      parent_(tree.num_links(), -1),
      force_(tree.num_links()),
      moment_(tree.num_links()) {
  for (const robot::JointInfo& j : model.joints) {
    const std::size_t child = tree.link_index(j.child_link);
    parent_[child] = static_cast<int>(tree.link_index(j.parent_link));
    if (j.type == robot::JointInfo::Type::Fixed) {
      continue;
    }
    Joint joint;
    joint.child = child;
    joint.prismatic = j.type == robot::JointInfo::Type::Prismatic;
    joint.axis = j.axis;
    if (j.mimic) {
      joint.q_index = model.actuated_index(j.mimic->joint);
      joint.multiplier = j.mimic->multiplier;
    } else {
      joint.q_index = model.actuated_index(j.name);
    }
    joints_.push_back(joint);
  }
}

void StaticTorques::compute(const std::vector<Eigen::Isometry3d>& world_from_link,
                            const std::vector<PointForce>& forces,
                            Eigen::Ref<Eigen::VectorXd> tau) const {
  const std::size_t n = tree_.num_links();
  if (world_from_link.size() != n) {
    throw std::invalid_argument(
        "StaticTorques::compute: " + std::to_string(world_from_link.size()) +
        " link poses, expected " + std::to_string(n));
  }
  if (static_cast<std::size_t>(tau.size()) != tree_.num_actuated()) {
    throw std::invalid_argument("StaticTorques::compute: tau has " + std::to_string(tau.size()) +
                                " entries, expected " + std::to_string(tree_.num_actuated()));
  }
  for (std::size_t l = 0; l < n; ++l) {
    const Eigen::Vector3d f = tree_.link_mass(l) * gravity_;
    force_[l] = f;
    moment_[l] = (world_from_link[l] * tree_.link_com(l)).cross(f);
  }
  for (const PointForce& pf : forces) {
    if (pf.link >= n) {
      throw std::invalid_argument("StaticTorques::compute: force on link index " +
                                  std::to_string(pf.link) + ", only " + std::to_string(n) +
                                  " links");
    }
    force_[pf.link] += pf.force;
    moment_[pf.link] += pf.point.cross(pf.force);
  }
  // Links are in topological order: children after parents, so a reverse sweep sums subtrees.
  for (std::size_t l = n; l-- > 0;) {
    if (parent_[l] >= 0) {
      force_[static_cast<std::size_t>(parent_[l])] += force_[l];
      moment_[static_cast<std::size_t>(parent_[l])] += moment_[l];
    }
  }
  tau.setZero();
  for (const Joint& j : joints_) {
    const Eigen::Isometry3d& frame = world_from_link[j.child];
    const Eigen::Vector3d axis = frame.linear() * j.axis;
    const double external =
        j.prismatic ? axis.dot(force_[j.child])
                    : axis.dot(moment_[j.child] - frame.translation().cross(force_[j.child]));
    tau[static_cast<Eigen::Index>(j.q_index)] -= j.multiplier * external;
  }
}

}  // namespace mindstep::planner
