#include "robot/kinematics.h"

#include <functional>
#include <stdexcept>

namespace mindstep::robot {

KinematicTree::KinematicTree(const RobotModel& model) : actuated_(model.actuated_joints) {
  num_actuated_ = actuated_.size();
  auto actuated_of = [&](const std::string& joint) -> int {
    for (std::size_t i = 0; i < actuated_.size(); ++i) {
      if (actuated_[i] == joint) {
        return static_cast<int>(i);
      }
    }
    return -1;
  };
  auto add_mass = [&](Link& l, const urdf::LinkConstSharedPtr& ul) {
    if (ul->inertial) {
      l.mass = ul->inertial->mass;
      l.com = pose_from_urdf(ul->inertial->origin).translation();
      total_mass_ += l.mass;
    }
  };

  const urdf::LinkConstSharedPtr root = model.urdf->getRoot();
  Link root_link;
  add_mass(root_link, root);
  links_.push_back(root_link);
  names_.push_back(root->name);

  // Depth-first over the joints in document order so that the link order is reproducible.
  std::function<void(const std::string&, int)> visit = [&](const std::string& parent, int pidx) {
    for (const JointInfo& j : model.joints) {
      if (j.parent_link != parent) {
        continue;
      }
      Link l;
      l.parent = pidx;
      l.type = j.type;
      l.origin = j.origin;
      l.axis = j.axis;
      if (j.type != JointInfo::Type::Fixed) {
        if (j.mimic) {
          l.q_index = actuated_of(j.mimic->joint);
          l.multiplier = j.mimic->multiplier;
          l.offset = j.mimic->offset;
        } else {
          l.q_index = actuated_of(j.name);
        }
        if (l.q_index < 0) {
          throw std::invalid_argument("KinematicTree: joint '" + j.name +
                                      "' is driven by no actuated joint");
        }
      }
      add_mass(l, model.urdf->getLink(j.child_link));
      links_.push_back(l);
      names_.push_back(j.child_link);
      visit(j.child_link, static_cast<int>(links_.size() - 1));
    }
  };
  visit(root->name, 0);
}

std::size_t KinematicTree::link_index(const std::string& link) const {
  for (std::size_t i = 0; i < names_.size(); ++i) {
    if (names_[i] == link) {
      return i;
    }
  }
  throw std::out_of_range("KinematicTree: no link named '" + link + "'");
}

void KinematicTree::forward(const Eigen::Isometry3d& base_pose,
                            const Eigen::Ref<const Eigen::VectorXd>& q,
                            std::vector<Eigen::Isometry3d>& world_from_link) const {
  if (static_cast<std::size_t>(q.size()) != num_actuated_) {
    throw std::invalid_argument("KinematicTree::forward: q has " + std::to_string(q.size()) +
                                " entries, the model has " + std::to_string(num_actuated_) +
                                " actuated joints");
  }
  if (world_from_link.size() != links_.size()) {
    throw std::invalid_argument("KinematicTree::forward: output has " +
                                std::to_string(world_from_link.size()) + " poses, the model has " +
                                std::to_string(links_.size()) + " links");
  }
  world_from_link[0] = base_pose;
  for (std::size_t i = 1; i < links_.size(); ++i) {
    const Link& l = links_[i];
    const Eigen::Isometry3d& parent = world_from_link[static_cast<std::size_t>(l.parent)];
    switch (l.type) {
      case JointInfo::Type::Fixed:
        world_from_link[i] = parent * l.origin;
        break;
      case JointInfo::Type::Revolute:
      case JointInfo::Type::Continuous: {
        const double angle = l.multiplier * q[l.q_index] + l.offset;
        world_from_link[i] = parent * l.origin * Eigen::AngleAxisd(angle, l.axis);
        break;
      }
      case JointInfo::Type::Prismatic: {
        const double d = l.multiplier * q[l.q_index] + l.offset;
        world_from_link[i] = parent * l.origin * Eigen::Translation3d(d * l.axis);
        break;
      }
    }
  }
}

Eigen::Vector3d KinematicTree::center_of_mass(
    const std::vector<Eigen::Isometry3d>& world_from_link) const {
  if (world_from_link.size() != links_.size()) {
    throw std::invalid_argument("KinematicTree::center_of_mass: got " +
                                std::to_string(world_from_link.size()) + " poses, the model has " +
                                std::to_string(links_.size()) + " links");
  }
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < links_.size(); ++i) {
    sum += links_[i].mass * (world_from_link[i] * links_[i].com);
  }
  return sum / total_mass_;
}

Eigen::VectorXd KinematicTree::joint_vector(const std::map<std::string, double>& joints) const {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(num_actuated_));
  for (const auto& [name, value] : joints) {
    bool found = false;
    for (std::size_t i = 0; i < actuated_.size() && !found; ++i) {
      if (actuated_[i] == name) {
        q[static_cast<Eigen::Index>(i)] = value;
        found = true;
      }
    }
    if (!found) {
      throw std::invalid_argument("joint map: '" + name + "' is not an actuated joint");
    }
  }
  return q;
}

std::map<std::string, Eigen::Isometry3d> link_poses(const RobotModel& model,
                                                    const Eigen::Isometry3d& base_pose,
                                                    const std::map<std::string, double>& joints) {
  const KinematicTree tree(model);
  std::vector<Eigen::Isometry3d> poses(tree.num_links());
  tree.forward(base_pose, tree.joint_vector(joints), poses);
  std::map<std::string, Eigen::Isometry3d> out;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    out.emplace(tree.link_names()[i], poses[i]);
  }
  return out;
}

}  // namespace mindstep::robot
