// Static joint torques against the principle of virtual work, by finite differences of forward
// kinematics: tau_j = dV/dq_j - sum f · dp/dq_j.
#include "planner/static_torques.h"

#include <gtest/gtest.h>

#include <random>

#include "support/shared_data.h"

namespace mindstep::planner {
namespace {

TEST(StaticTorques, MatchesVirtualWorkOfGravityAndContactForces) {
  const robot::RobotModel model =
      robot::load_robot(mindstep::test::source_dir() / "models/hrp2/robot.yaml");
  const robot::KinematicTree tree(model);
  const StaticTorques torques(model, tree);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int trial = 0; trial < 5; ++trial) {
    Eigen::VectorXd q = model.half_sitting_vector();
    for (Eigen::Index j = 0; j < q.size(); ++j) {
      const robot::JointInfo& info =
          model.joint(model.actuated_joints[static_cast<std::size_t>(j)]);
      q[j] = std::clamp(q[j] + 0.3 * unit(rng), info.lower, info.upper);
    }
    Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
    base.translation() = Eigen::Vector3d(0.1 * unit(rng), 0.1 * unit(rng), 0.65);
    base.linear() =
        Eigen::AngleAxisd(0.2 * unit(rng), Eigen::Vector3d(unit(rng), unit(rng), 1.0).normalized())
            .toRotationMatrix();
    // Forces at fixed points of three links (feet and a hand), in link coordinates.
    struct Applied {
      std::size_t link;
      Eigen::Vector3d local, force;
    };
    const std::vector<Applied> applied{
        {tree.link_index("LLEG_LINK5"), {0.1, 0.05, -0.1}, {10 * unit(rng), 10 * unit(rng), 300}},
        {tree.link_index("RLEG_LINK5"), {-0.1, -0.05, -0.1}, {10 * unit(rng), 10 * unit(rng), 250}},
        {tree.link_index("LARM_LINK5"), {0.0, 0.02, -0.1}, {20 * unit(rng), 5 * unit(rng), 40}}};
    std::vector<Eigen::Isometry3d> poses(tree.num_links());
    auto evaluate = [&](const Eigen::VectorXd& qq, double& potential, Eigen::VectorXd& points) {
      tree.forward(base, qq, poses);
      potential = tree.total_mass() * 9.81 * tree.center_of_mass(poses).z();
      points.resize(static_cast<Eigen::Index>(3 * applied.size()));
      for (std::size_t i = 0; i < applied.size(); ++i) {
        points.segment<3>(static_cast<Eigen::Index>(3 * i)) =
            poses[applied[i].link] * applied[i].local;
      }
    };
    double v0 = 0.0;
    Eigen::VectorXd p0;
    evaluate(q, v0, p0);
    std::vector<PointForce> forces;
    for (std::size_t i = 0; i < applied.size(); ++i) {
      forces.push_back(
          {applied[i].link, p0.segment<3>(static_cast<Eigen::Index>(3 * i)), applied[i].force});
    }
    Eigen::VectorXd tau(q.size());
    torques.compute(poses, forces, tau);
    const double h = 1e-6;
    for (Eigen::Index j = 0; j < q.size(); ++j) {
      Eigen::VectorXd qp = q, qm = q;
      qp[j] += h;
      qm[j] -= h;
      double vp = 0.0, vm = 0.0;
      Eigen::VectorXd pp, pm;
      evaluate(qp, vp, pp);
      evaluate(qm, vm, pm);
      double expected = (vp - vm) / (2 * h);
      for (std::size_t i = 0; i < applied.size(); ++i) {
        const Eigen::Index o = static_cast<Eigen::Index>(3 * i);
        expected -= applied[i].force.dot((pp.segment<3>(o) - pm.segment<3>(o)) / (2 * h));
      }
      EXPECT_NEAR(tau[j], expected, 1e-4 * (1.0 + std::abs(expected)))
          << model.actuated_joints[static_cast<std::size_t>(j)] << " trial " << trial;
    }
  }
}

TEST(StaticTorques, RejectsWrongSizes) {
  const robot::RobotModel model =
      robot::load_robot(mindstep::test::source_dir() / "models/hrp2/robot.yaml");
  const robot::KinematicTree tree(model);
  const StaticTorques torques(model, tree);
  std::vector<Eigen::Isometry3d> poses(tree.num_links());
  Eigen::VectorXd tau(3);
  EXPECT_THROW(torques.compute(poses, {}, tau), std::invalid_argument);
  std::vector<Eigen::Isometry3d> few(2);
  Eigen::VectorXd ok(static_cast<Eigen::Index>(tree.num_actuated()));
  EXPECT_THROW(torques.compute(few, {}, ok), std::invalid_argument);
}

}  // namespace
}  // namespace mindstep::planner
