#include "planner/chain_jacobian.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace mindstep::planner {

namespace {

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d s;
  s << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return s;
}

}  // namespace

Eigen::Matrix3d so3_left_jacobian(const Eigen::Vector3d& r) {
  const double t = r.norm();
  const Eigen::Matrix3d k = skew(r);
  // Series below 1e-4 rad: the closed-form coefficients lose all digits to cancellation.
  const double a = t < 1e-4 ? 0.5 - t * t / 24.0 : (1.0 - std::cos(t)) / (t * t);
  const double b = t < 1e-4 ? 1.0 / 6.0 - t * t / 120.0 : (t - std::sin(t)) / (t * t * t);
  return Eigen::Matrix3d::Identity() + a * k + b * k * k;
}

Eigen::Matrix3d so3_left_jacobian_inverse(const Eigen::Vector3d& r) {
  const double t = r.norm();
  const Eigen::Matrix3d k = skew(r);
  const double c = t < 1e-4 ? 1.0 / 12.0 + t * t / 720.0
                            : 1.0 / (t * t) - (1.0 + std::cos(t)) / (2.0 * t * std::sin(t));
  return Eigen::Matrix3d::Identity() - 0.5 * k + c * k * k;
}

ChainJacobian::ChainJacobian(const robot::RobotModel& model, const robot::KinematicTree& tree)
    : tree_(tree),
      parent_(tree.num_links(), -1),
      joint_(tree.num_links()),
      sub_mass_(tree.num_links()),
      sub_moment_(tree.num_links()) {
  for (const robot::JointInfo& j : model.joints) {
    const std::size_t child = tree.link_index(j.child_link);
    parent_[child] = static_cast<int>(tree.link_index(j.parent_link));
    if (j.type == robot::JointInfo::Type::Fixed) {
      continue;
    }
    Joint& joint = joint_[child];
    joint.movable = true;
    joint.prismatic = j.type == robot::JointInfo::Type::Prismatic;
    joint.axis = j.axis;
    if (j.mimic) {
      joint.q_index = static_cast<int>(model.actuated_index(j.mimic->joint));
      joint.multiplier = j.mimic->multiplier;
    } else {
      joint.q_index = static_cast<int>(model.actuated_index(j.name));
    }
  }
}

void ChainJacobian::point(const std::vector<Eigen::Isometry3d>& poses,
                          const Eigen::Vector3d& base_r, std::size_t link, const Eigen::Vector3d& p,
                          Eigen::Ref<Eigen::MatrixXd> j) const {
  if (j.rows() != 3 || j.cols() != num_params()) {
    throw std::invalid_argument("ChainJacobian::point: Jacobian is " + std::to_string(j.rows()) +
                                "x" + std::to_string(j.cols()) + ", expected 3x" +
                                std::to_string(num_params()));
  }
  j.setZero();
  j.leftCols<3>().setIdentity();
  j.middleCols<3>(3) = -skew(p - poses[0].translation()) * so3_left_jacobian(base_r);
  for (int l = static_cast<int>(link); l > 0; l = parent_[static_cast<std::size_t>(l)]) {
    const Joint& jt = joint_[static_cast<std::size_t>(l)];
    if (!jt.movable) {
      continue;
    }
    const Eigen::Isometry3d& frame = poses[static_cast<std::size_t>(l)];
    const Eigen::Vector3d a = frame.linear() * jt.axis;
    j.col(6 + jt.q_index) +=
        jt.multiplier * (jt.prismatic ? a : Eigen::Vector3d(a.cross(p - frame.translation())));
  }
}

void ChainJacobian::angular(const std::vector<Eigen::Isometry3d>& poses,
                            const Eigen::Vector3d& base_r, std::size_t link,
                            Eigen::Ref<Eigen::MatrixXd> j) const {
  if (j.rows() != 3 || j.cols() != num_params()) {
    throw std::invalid_argument("ChainJacobian::angular: Jacobian is " + std::to_string(j.rows()) +
                                "x" + std::to_string(j.cols()) + ", expected 3x" +
                                std::to_string(num_params()));
  }
  j.setZero();
  j.middleCols<3>(3) = so3_left_jacobian(base_r);
  for (int l = static_cast<int>(link); l > 0; l = parent_[static_cast<std::size_t>(l)]) {
    const Joint& jt = joint_[static_cast<std::size_t>(l)];
    if (jt.movable && !jt.prismatic) {
      j.col(6 + jt.q_index) +=
          jt.multiplier * (poses[static_cast<std::size_t>(l)].linear() * jt.axis);
    }
  }
}

void ChainJacobian::com(const std::vector<Eigen::Isometry3d>& poses, const Eigen::Vector3d& base_r,
                        Eigen::Ref<Eigen::MatrixXd> j) const {
  if (j.rows() != 3 || j.cols() != num_params()) {
    throw std::invalid_argument("ChainJacobian::com: Jacobian is " + std::to_string(j.rows()) +
                                "x" + std::to_string(j.cols()) + ", expected 3x" +
                                std::to_string(num_params()));
  }
  const std::size_t n = tree_.num_links();
  for (std::size_t l = 0; l < n; ++l) {
    sub_mass_[l] = tree_.link_mass(l);
    sub_moment_[l] = tree_.link_mass(l) * (poses[l] * tree_.link_com(l));
  }
  // Topological order: a reverse sweep accumulates every subtree into its parent.
  for (std::size_t l = n; l-- > 1;) {
    const auto p = static_cast<std::size_t>(parent_[l]);
    sub_mass_[p] += sub_mass_[l];
    sub_moment_[p] += sub_moment_[l];
  }
  const double total = tree_.total_mass();
  const Eigen::Vector3d c = sub_moment_[0] / total;
  j.setZero();
  j.leftCols<3>().setIdentity();
  j.middleCols<3>(3) = -skew(c - poses[0].translation()) * so3_left_jacobian(base_r);
  // A joint moves its whole subtree: the CoM moves by the subtree's mass share times the motion
  // of the subtree's CoM.
  for (std::size_t l = 1; l < n; ++l) {
    const Joint& jt = joint_[l];
    if (!jt.movable || sub_mass_[l] <= 0.0) {
      continue;
    }
    const Eigen::Vector3d a = poses[l].linear() * jt.axis;
    const Eigen::Vector3d v =
        jt.prismatic
            ? Eigen::Vector3d(sub_mass_[l] * a)
            : Eigen::Vector3d(a.cross(sub_moment_[l] - sub_mass_[l] * poses[l].translation()));
    j.col(6 + jt.q_index) += jt.multiplier / total * v;
  }
}

}  // namespace mindstep::planner
