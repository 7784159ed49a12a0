#include "stance_ik.h"

#include <Eigen/Dense>
#include <algorithm>

namespace mindstep::controller::test {

namespace {

Eigen::Vector3d rotation_error(const Eigen::Matrix3d& target, const Eigen::Matrix3d& current) {
  const Eigen::AngleAxisd aa(target * current.transpose());
  return aa.angle() * aa.axis();
}

struct Evaluator {
  const robot::RobotModel& model;
  const robot::KinematicTree& tree;
  const std::vector<SurfaceTarget>& targets;
  Eigen::Vector2d com_xy;
  std::vector<Eigen::Isometry3d> poses;
  std::vector<std::size_t> links;
  std::vector<const robot::ContactSurface*> surfaces;

  Evaluator(const robot::RobotModel& m, const robot::KinematicTree& t,
            const std::vector<SurfaceTarget>& tg, const Eigen::Vector2d& c)
      : model(m), tree(t), targets(tg), com_xy(c), poses(t.num_links()) {
    for (const SurfaceTarget& s : targets) {
      surfaces.push_back(&model.surface(s.robot_surface));
      links.push_back(tree.link_index(surfaces.back()->frame));
    }
  }
  Eigen::Index size() const { return static_cast<Eigen::Index>(6 * targets.size() + 2); }

  Eigen::VectorXd residual(const Eigen::Isometry3d& base, const Eigen::VectorXd& q) {
    tree.forward(base, q, poses);
    Eigen::VectorXd r(size());
    for (std::size_t i = 0; i < targets.size(); ++i) {
      const Eigen::Isometry3d p = poses[links[i]] * surfaces[i]->pose;
      r.segment<3>(static_cast<Eigen::Index>(6 * i)) =
          targets[i].pose.translation() - p.translation();
      r.segment<3>(static_cast<Eigen::Index>(6 * i + 3)) =
          rotation_error(targets[i].pose.linear(), p.linear());
    }
    r.tail<2>() = com_xy - tree.center_of_mass(poses).head<2>();
    return r;
  }
};

Eigen::Isometry3d perturb(const Eigen::Isometry3d& base, const Eigen::VectorXd& dx) {
  Eigen::Isometry3d b = base;
  b.translation() += dx.head<3>();
  const Eigen::Vector3d w = dx.segment<3>(3);
  if (w.norm() > 0.0) {
    b.linear() = Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix() * base.linear();
  }
  return b;
}

}  // namespace

StanceResult solve_stance(const robot::RobotModel& model, const robot::KinematicTree& tree,
                          const std::vector<SurfaceTarget>& targets, const Eigen::Vector2d& com_xy,
                          Eigen::Isometry3d base, Eigen::VectorXd q, int iterations) {
  Evaluator eval(model, tree, targets, com_xy);
  const Eigen::Index nq = q.size();
  const Eigen::Index nx = 6 + nq;
  Eigen::VectorXd lower(nq), upper(nq);
  for (Eigen::Index j = 0; j < nq; ++j) {
    const robot::JointInfo& info = model.joint(model.actuated_joints[static_cast<std::size_t>(j)]);
    // Stay a little inside the limits so the controller has room to regulate.
    lower[j] = info.lower + 0.02;
    upper[j] = info.upper - 0.02;
  }
  const Eigen::VectorXd q_ref = q;
  const Eigen::Isometry3d base_ref = base;
  constexpr double kStep = 1e-7;
  for (int it = 0; it < iterations; ++it) {
    const Eigen::VectorXd r = eval.residual(base, q);
    Eigen::MatrixXd J(r.size(), nx);
    for (Eigen::Index i = 0; i < nx; ++i) {
      Eigen::VectorXd dx = Eigen::VectorXd::Zero(nx);
      dx[i] = kStep;
      Eigen::VectorXd qp = q;
      if (i >= 6) qp[i - 6] += kStep;
      J.col(i) = (eval.residual(perturb(base, dx.head<6>()), qp) - r) / kStep;
    }
    // Posture regularisation towards the start, faded out so the last iterations are plain
    // damped Gauss-Newton and the targets are met to numerical precision.
    const double w = it < iterations / 2 ? 1e-2 : 0.0;
    Eigen::VectorXd dev(nx);
    dev.head<3>() = base.translation() - base_ref.translation();
    dev.segment<3>(3) = -rotation_error(base_ref.linear(), base.linear());
    dev.tail(nq) = q - q_ref;
    const Eigen::MatrixXd H = J.transpose() * J + (w + 1e-6) * Eigen::MatrixXd::Identity(nx, nx);
    const Eigen::VectorXd step = H.ldlt().solve(-J.transpose() * r - w * dev);
    base = perturb(base, step.head<6>());
    q = (q + step.tail(nq)).cwiseMax(lower).cwiseMin(upper);
  }
  StanceResult res;
  const Eigen::VectorXd r = eval.residual(base, q);
  res.base = base;
  res.q = q;
  res.com = tree.center_of_mass(eval.poses);
  for (std::size_t i = 0; i < targets.size(); ++i) {
    res.max_position_error =
        std::max(res.max_position_error, r.segment<3>(static_cast<Eigen::Index>(6 * i)).norm());
    res.max_orientation_error = std::max(res.max_orientation_error,
                                         r.segment<3>(static_cast<Eigen::Index>(6 * i + 3)).norm());
  }
  res.com_xy_error = r.tail<2>().norm();
  return res;
}

}  // namespace mindstep::controller::test
