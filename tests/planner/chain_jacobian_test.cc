// The posture generator's analytic Jacobians against central finite differences, on random
// seeded configurations of the HRP-2-class model: ChainJacobian (points, link rotations, the
// whole-body CoM) against differences of KinematicTree::forward(), and the generator's smooth
// residuals (contact position / orientation, equilibrium wrench) against differences of the
// residuals themselves.
#include "planner/chain_jacobian.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "planner/posture_generator.h"
#include "support/shared_data.h"

namespace mindstep::planner {
namespace {

robot::RobotModel load_hrp2() {
  return robot::load_robot(mindstep::test::source_dir() / "models/hrp2/robot.yaml");
}

Eigen::Isometry3d base_from(const Eigen::VectorXd& x) {
  Eigen::Isometry3d b = Eigen::Isometry3d::Identity();
  b.translation() = x.head<3>();
  const Eigen::Vector3d r = x.segment<3>(3);
  if (r.norm() > 0.0) b.linear() = Eigen::AngleAxisd(r.norm(), r.normalized()).toRotationMatrix();
  return b;
}

Eigen::Vector3d log_map(const Eigen::Matrix3d& r) {
  const Eigen::AngleAxisd aa(r);
  return aa.angle() * aa.axis();
}

/// Max-abs error relative to the Jacobian's max-abs entry.
double relative_error(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).cwiseAbs().maxCoeff() / std::max(1e-12, b.cwiseAbs().maxCoeff());
}

/// x = (base position, base rotation vector, joints): random, joints inside their limits.
Eigen::VectorXd random_x(const robot::RobotModel& model, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0), unit(0.0, 1.0);
  const std::size_t n = model.actuated_joints.size();
  Eigen::VectorXd x(6 + static_cast<Eigen::Index>(n));
  x.head<3>() << 0.3 * u(rng), 0.3 * u(rng), 0.6 + 0.1 * u(rng);
  x.segment<3>(3) << 0.8 * u(rng), 0.8 * u(rng), 1.5 * u(rng);
  for (std::size_t j = 0; j < n; ++j) {
    const robot::JointInfo& info = model.joint(model.actuated_joints[j]);
    x[6 + static_cast<Eigen::Index>(j)] = info.lower + (info.upper - info.lower) * unit(rng);
  }
  return x;
}

TEST(ChainJacobianTest, PointsRotationsAndComMatchFiniteDifferences) {
  const robot::RobotModel model = load_hrp2();
  const robot::KinematicTree tree(model);
  const ChainJacobian chain(model, tree);
  const int p = chain.num_params();
  ASSERT_EQ(p, 6 + static_cast<int>(tree.num_actuated()));
  std::mt19937_64 rng(20261213);
  std::uniform_real_distribution<double> u(-0.1, 0.1);
  std::vector<Eigen::Isometry3d> poses(tree.num_links()), plus(poses), minus(poses);
  const std::vector<std::string> links{"LLEG_LINK5", "RLEG_LINK5", "LARM_LINK5",
                                       "RARM_LINK5", "HEAD_LINK1", model.root_link()};
  const double h = 1e-6;
  double worst_point = 0.0, worst_angular = 0.0, worst_com = 0.0;
  for (int trial = 0; trial < 10; ++trial) {
    const Eigen::VectorXd x = random_x(model, rng);
    tree.forward(base_from(x), x.tail(x.size() - 6), poses);
    for (const std::string& name : links) {
      const std::size_t link = tree.link_index(name);
      const Eigen::Vector3d local(u(rng), u(rng), u(rng));
      Eigen::MatrixXd jp(3, p), jw(3, p), fp(3, p), fw(3, p);
      chain.point(poses, x.segment<3>(3), link, poses[link] * local, jp);
      chain.angular(poses, x.segment<3>(3), link, jw);
      for (int c = 0; c < p; ++c) {
        Eigen::VectorXd xp = x, xm = x;
        xp[c] += h;
        xm[c] -= h;
        tree.forward(base_from(xp), xp.tail(x.size() - 6), plus);
        tree.forward(base_from(xm), xm.tail(x.size() - 6), minus);
        fp.col(c) = (plus[link] * local - minus[link] * local) / (2.0 * h);
        fw.col(c) = (log_map(plus[link].linear() * poses[link].linear().transpose()) -
                     log_map(minus[link].linear() * poses[link].linear().transpose())) /
                    (2.0 * h);
      }
      worst_point = std::max(worst_point, relative_error(jp, fp));
      worst_angular = std::max(worst_angular, relative_error(jw, fw));
    }
    Eigen::MatrixXd jc(3, p), fc(3, p);
    chain.com(poses, x.segment<3>(3), jc);
    for (int c = 0; c < p; ++c) {
      Eigen::VectorXd xp = x, xm = x;
      xp[c] += h;
      xm[c] -= h;
      tree.forward(base_from(xp), xp.tail(x.size() - 6), plus);
      tree.forward(base_from(xm), xm.tail(x.size() - 6), minus);
      fc.col(c) = (tree.center_of_mass(plus) - tree.center_of_mass(minus)) / (2.0 * h);
    }
    worst_com = std::max(worst_com, relative_error(jc, fc));
  }
  std::cout << "relative errors: point " << worst_point << ", angular " << worst_angular << ", com "
            << worst_com << "\n";
  EXPECT_LT(worst_point, 1e-6);
  EXPECT_LT(worst_angular, 1e-6);
  EXPECT_LT(worst_com, 1e-6);
}

TEST(ChainJacobianTest, LeftJacobianAndItsInverse) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  for (int trial = 0; trial < 20; ++trial) {
    // Includes tiny angles, where the closed forms switch to their series.
    const double scale = trial < 5 ? 1e-6 : 1.0;
    const Eigen::Vector3d r = scale * Eigen::Vector3d(u(rng), u(rng), u(rng));
    EXPECT_LT(
        (so3_left_jacobian(r) * so3_left_jacobian_inverse(r) - Eigen::Matrix3d::Identity()).norm(),
        1e-12);
    // exp(r + d) exp(r)^T = exp(Jl(r) d) to first order.
    const Eigen::Matrix3d er = base_from((Eigen::VectorXd(6) << 0, 0, 0, r).finished()).linear();
    const double h = 1e-6;
    Eigen::Matrix3d fd;
    for (int c = 0; c < 3; ++c) {
      Eigen::VectorXd xp(6), xm(6);
      xp << 0, 0, 0, r;
      xm = xp;
      xp[3 + c] += h;
      xm[3 + c] -= h;
      fd.col(c) = (log_map(base_from(xp).linear() * er.transpose()) -
                   log_map(base_from(xm).linear() * er.transpose())) /
                  (2.0 * h);
    }
    EXPECT_LT((so3_left_jacobian(r) - fd).cwiseAbs().maxCoeff(), 1e-8) << r.transpose();
  }
}

/// The residual blocks solve() hands Ceres: analytic Jacobian against central differences of
/// the residuals, on the stair with both soles, then with a palm too.
TEST(ChainJacobianTest, PostureResidualJacobiansMatchFiniteDifferences) {
  const robot::RobotModel model = load_hrp2();
  const robot::Scene scene =
      robot::load_scene(mindstep::test::source_dir() / "models/scenes/handrail_step.yaml", model);
  const PostureGenerator generator(model, scene);
  const std::vector<std::vector<Contact>> states{
      {{"LeftSole", "floor_top", {0.0195, 0.095}, 0.0},
       {"RightSole", "step_top", {-0.12, -0.095}, 0.0}},
      {{"LeftSole", "floor_top", {0.0195, 0.095}, 0.0},
       {"RightSole", "floor_top", {0.0195, -0.095}, 0.0},
       {"LeftPalm", "rail_top", {-0.3, 0.0}, 3.141592653589793}}};
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> w(0.05, 0.4);
  const double h = 1e-6;
  double worst = 0.0;
  for (const auto& contacts : states) {
    for (int trial = 0; trial < 5; ++trial) {
      const Eigen::VectorXd xk = random_x(model, rng);
      Eigen::VectorXd x(xk.size() + 16 * static_cast<Eigen::Index>(contacts.size()));
      x.head(xk.size()) = xk;
      for (Eigen::Index i = xk.size(); i < x.size(); ++i) x[i] = w(rng);
      Eigen::VectorXd r, rp, rm;
      Eigen::MatrixXd ja;
      generator.smooth_residuals(contacts, x, r, &ja);
      ASSERT_EQ(ja.rows(), r.size());
      ASSERT_EQ(ja.cols(), x.size());
      Eigen::MatrixXd fd(ja.rows(), ja.cols());
      for (Eigen::Index c = 0; c < x.size(); ++c) {
        Eigen::VectorXd xp = x, xm = x;
        xp[c] += h;
        xm[c] -= h;
        generator.smooth_residuals(contacts, xp, rp, nullptr);
        generator.smooth_residuals(contacts, xm, rm, nullptr);
        fd.col(c) = (rp - rm) / (2.0 * h);
      }
      // Per residual block (contacts, equilibrium): their scales differ by orders of magnitude.
      const Eigen::Index kc = 6 * static_cast<Eigen::Index>(contacts.size());
      worst = std::max(worst, relative_error(ja.topRows(kc), fd.topRows(kc)));
      worst = std::max(worst, relative_error(ja.bottomRows(6), fd.bottomRows(6)));
      // Not vacuous: the Jacobian is far from zero and depends on the configuration.
      EXPECT_GT(ja.cwiseAbs().maxCoeff(), 1.0);
    }
  }
  std::cout << "worst relative error of the residual Jacobians: " << worst << "\n";
  EXPECT_LT(worst, 1e-6);
}

}  // namespace
}  // namespace mindstep::planner
