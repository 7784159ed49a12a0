// Each residual block of the posture generator (posture_costs.h) on its own, at seeded random
// postures of the HRP-2-class model: the analytic Jacobians against central finite differences
// of the residuals, every residual against an independent computation (fresh forward kinematics,
// the corner forces summed by hand, the static torques from the chain Jacobians as
// tau = -Jc^T m g - sum Jp^T f, the foot-floor distance from the box geometry), and the
// numerically differenced hinges against the physics they encode (a hinge on the sole-floor
// distance falls by weight per metre the base rises; an inactive torque hinge has a zero row).
#include "planner/posture_costs.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <random>

#include "planner/posture_problem.h"
#include "robot/collision_geometry.h"
#include "support/shared_data.h"

namespace mindstep::planner::costs {
namespace {

/// Residuals and the dense Jacobian (blocks side by side) of a cost at parameter blocks `x`.
struct Evaluation {
  Eigen::VectorXd r;
  Eigen::MatrixXd j;
};

Evaluation evaluate(const ceres::CostFunction& cost, const std::vector<Eigen::VectorXd>& x,
                    bool jacobian) {
  const std::vector<int32_t>& sizes = cost.parameter_block_sizes();
  EXPECT_EQ(sizes.size(), x.size());
  std::vector<const double*> blocks;
  int cols = 0;
  for (std::size_t b = 0; b < x.size(); ++b) {
    EXPECT_EQ(sizes[b], x[b].size()) << "block " << b;
    blocks.push_back(x[b].data());
    cols += sizes[b];
  }
  const int m = cost.num_residuals();
  Evaluation e;
  e.r.resize(m);
  std::vector<RowMajor> jac(x.size());
  std::vector<double*> ptrs;
  for (std::size_t b = 0; b < x.size(); ++b) {
    jac[b].resize(m, sizes[b]);
    ptrs.push_back(jac[b].data());
  }
  EXPECT_TRUE(cost.Evaluate(blocks.data(), e.r.data(), jacobian ? ptrs.data() : nullptr));
  if (jacobian) {
    e.j.resize(m, cols);
    int col = 0;
    for (std::size_t b = 0; b < x.size(); ++b) {
      e.j.middleCols(col, sizes[b]) = jac[b];
      col += sizes[b];
    }
  }
  return e;
}

/// Central differences of the residuals with step h per parameter.
Eigen::MatrixXd central_differences(const ceres::CostFunction& cost,
                                    const std::vector<Eigen::VectorXd>& x, double h) {
  std::vector<Eigen::Index> cols;
  Eigen::Index total = 0;
  for (const Eigen::VectorXd& b : x) total += b.size();
  Eigen::MatrixXd fd(cost.num_residuals(), total);
  Eigen::Index col = 0;
  for (std::size_t b = 0; b < x.size(); ++b) {
    for (Eigen::Index c = 0; c < x[b].size(); ++c, ++col) {
      std::vector<Eigen::VectorXd> xp = x, xm = x;
      xp[b][c] += h;
      xm[b][c] -= h;
      fd.col(col) = (evaluate(cost, xp, false).r - evaluate(cost, xm, false).r) / (2.0 * h);
    }
  }
  return fd;
}

/// Max-abs error relative to the reference's max-abs entry.
double relative_error(const Eigen::MatrixXd& a, const Eigen::MatrixXd& reference) {
  return (a - reference).cwiseAbs().maxCoeff() / std::max(1e-12, reference.cwiseAbs().maxCoeff());
}

class PostureCostsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ctx.tree = &tree;
    ctx.torques = &torques;
    ctx.collisions = &collisions;
    ctx.config = &config;
    ctx.chain = &chain;
    ctx.effort.resize(static_cast<Eigen::Index>(tree.num_actuated()));
    for (std::size_t j = 0; j < model.actuated_joints.size(); ++j) {
      ctx.effort[static_cast<Eigen::Index>(j)] = model.joint(model.actuated_joints[j]).effort;
    }
    ctx.weight = tree.total_mass() * 9.81;
    // Soles on the floor and the step, a palm on the rail: three contacts, two scene normals.
    ctx.contacts = resolve_contacts(model, scene, tree,
                                    {{"LeftSole", "floor_top", {0.0195, 0.095}, 0.0},
                                     {"RightSole", "step_top", {-0.12, -0.095}, 0.0},
                                     {"LeftPalm", "rail_top", {-0.3, 0.0}, 3.141592653589793}},
                                    config.support_margin);
  }

  /// Base (position, rotation vector) and joints inside their limits, random.
  std::vector<Eigen::VectorXd> random_posture() {
    std::uniform_real_distribution<double> u(-1.0, 1.0), unit(0.0, 1.0);
    Eigen::VectorXd base(kBaseSize);
    base << 0.3 * u(rng), 0.3 * u(rng), 0.6 + 0.1 * u(rng), 0.8 * u(rng), 0.8 * u(rng),
        1.5 * u(rng);
    Eigen::VectorXd q(static_cast<Eigen::Index>(tree.num_actuated()));
    for (std::size_t j = 0; j < model.actuated_joints.size(); ++j) {
      const robot::JointInfo& info = model.joint(model.actuated_joints[j]);
      q[static_cast<Eigen::Index>(j)] = info.lower + (info.upper - info.lower) * unit(rng);
    }
    return {base, q};
  }

  /// A random posture plus random edge-weight parameters for every contact.
  std::vector<Eigen::VectorXd> random_with_weights(double low, double high) {
    std::vector<Eigen::VectorXd> x = random_posture();
    std::uniform_real_distribution<double> w(low, high);
    for (std::size_t i = 0; i < ctx.contacts.size(); ++i) {
      Eigen::VectorXd s(kWeightsPerContact);
      for (Eigen::Index e = 0; e < s.size(); ++e) s[e] = w(rng);
      x.push_back(s);
    }
    return x;
  }

  std::vector<Eigen::Isometry3d> poses_of(const std::vector<Eigen::VectorXd>& x) const {
    std::vector<Eigen::Isometry3d> poses(tree.num_links());
    tree.forward(base_from_params(x[0].data()), x[1], poses);
    return poses;
  }

  /// Corner forces (world, N) summed by hand: m g sum_e s_e² edge_e.
  Eigen::Vector3d force_of(const ContactData& c, const Eigen::VectorXd& s, int corner) const {
    Eigen::Vector3d f = Eigen::Vector3d::Zero();
    for (int e = 0; e < kEdgesPerCorner; ++e) {
      const double se = s[corner * kEdgesPerCorner + e];
      f += ctx.weight * se * se * c.edges[static_cast<std::size_t>(e)];
    }
    return f;
  }

  robot::RobotModel model =
      robot::load_robot(mindstep::test::source_dir() / "models/hrp2/robot.yaml");
  robot::Scene scene =
      robot::load_scene(mindstep::test::source_dir() / "models/scenes/handrail_step.yaml", model);
  robot::KinematicTree tree{model};
  StaticTorques torques{model, tree};
  CollisionChecker collisions{model, scene, tree};
  ChainJacobian chain{model, tree};
  PostureGeneratorConfig config;
  SolveContext ctx;
  std::mt19937_64 rng{20261216};
};

TEST_F(PostureCostsTest, ContactCostJacobianAndResiduals) {
  const auto cost = contact_cost(ctx, true, true);
  ASSERT_EQ(cost->num_residuals(), 6 * static_cast<int>(ctx.contacts.size()));
  double worst = 0.0;
  for (int trial = 0; trial < 5; ++trial) {
    const std::vector<Eigen::VectorXd> x = random_posture();
    const Evaluation e = evaluate(*cost, x, true);
    worst = std::max(worst, relative_error(e.j, central_differences(*cost, x, 1e-6)));
    EXPECT_GT(e.j.cwiseAbs().maxCoeff(), 1.0);
    const std::vector<Eigen::Isometry3d> poses = poses_of(x);
    for (std::size_t i = 0; i < ctx.contacts.size(); ++i) {
      const ContactData& c = ctx.contacts[i];
      const Eigen::Isometry3d error = c.target.inverse() * (poses[c.link] * c.surface_in_link);
      const Eigen::AngleAxisd angle(error.linear());
      const auto row = static_cast<Eigen::Index>(6 * i);
      EXPECT_NEAR((e.r.segment<3>(row) / config.weight_position - error.translation()).norm(), 0.0,
                  1e-9);
      EXPECT_NEAR(
          (e.r.segment<3>(row + 3) / config.weight_orientation - angle.angle() * angle.axis())
              .norm(),
          0.0, 1e-7);
    }
  }
  std::cout << "contact cost: worst relative Jacobian error " << worst << "\n";
  EXPECT_LT(worst, 1e-6);
}

TEST_F(PostureCostsTest, EquilibriumCostJacobianAndResiduals) {
  const auto cost = equilibrium_cost(ctx, true, true);
  ASSERT_EQ(cost->num_residuals(), 6);
  double worst = 0.0;
  for (int trial = 0; trial < 5; ++trial) {
    const std::vector<Eigen::VectorXd> x = random_with_weights(0.05, 0.4);
    const Evaluation e = evaluate(*cost, x, true);
    worst = std::max(worst, relative_error(e.j, central_differences(*cost, x, 1e-6)));
    const std::vector<Eigen::Isometry3d> poses = poses_of(x);
    const Eigen::Vector3d com = tree.center_of_mass(poses);
    Eigen::Vector3d force = tree.total_mass() * Eigen::Vector3d(0.0, 0.0, -9.81);
    Eigen::Vector3d moment = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < ctx.contacts.size(); ++i) {
      const ContactData& c = ctx.contacts[i];
      for (int k = 0; k < 4; ++k) {
        const Eigen::Vector3d f = force_of(c, x[2 + i], k);
        force += f;
        moment += (poses[c.link] * c.corners_in_link[static_cast<std::size_t>(k)] - com).cross(f);
      }
    }
    const double scale = config.weight_equilibrium / ctx.weight;
    EXPECT_NEAR((e.r.head<3>() - scale * force).norm(), 0.0, 1e-9 * e.r.norm());
    EXPECT_NEAR((e.r.tail<3>() - scale * moment).norm(), 0.0, 1e-9 * e.r.norm());
  }
  std::cout << "equilibrium cost: worst relative Jacobian error " << worst << "\n";
  EXPECT_LT(worst, 1e-6);
}

TEST_F(PostureCostsTest, ComPullJacobianAndResiduals) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const Eigen::Vector3d& target :
       {Eigen::Vector3d(0.1, -0.05, nan), Eigen::Vector3d(0.1, -0.05, 0.7)}) {
    const auto cost = com_pull_cost(ctx, target, 30.0);
    const int rows = std::isfinite(target.z()) ? 3 : 2;
    ASSERT_EQ(cost->num_residuals(), rows);
    for (int trial = 0; trial < 3; ++trial) {
      const std::vector<Eigen::VectorXd> x = random_posture();
      const Evaluation e = evaluate(*cost, x, true);
      EXPECT_LT(relative_error(e.j, central_differences(*cost, x, 1e-6)), 1e-6);
      const Eigen::Vector3d com = tree.center_of_mass(poses_of(x));
      EXPECT_NEAR((e.r - 30.0 * (com - target).head(rows)).norm(), 0.0, 1e-12);
    }
  }
}

TEST_F(PostureCostsTest, BaseYawAndLinearCostsAreExact) {
  const auto yaw = base_yaw_cost(10.0, 0.3);
  Eigen::VectorXd offset(5);
  offset << 0.1, -0.2, 0.3, 0.0, 1.0;
  const auto linear = linear_cost(2.5, offset);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 3; ++trial) {
    Eigen::VectorXd base(kBaseSize), v(5);
    for (Eigen::Index i = 0; i < base.size(); ++i) base[i] = u(rng);
    for (Eigen::Index i = 0; i < v.size(); ++i) v[i] = u(rng);
    const Evaluation ey = evaluate(*yaw, {base}, true);
    EXPECT_DOUBLE_EQ(ey.r[0], 10.0 * (base[5] - 0.3));
    EXPECT_LT(relative_error(ey.j, central_differences(*yaw, {base}, 1e-6)), 1e-9);
    const Evaluation el = evaluate(*linear, {v}, true);
    EXPECT_LT((el.r - 2.5 * (v - offset)).norm(), 1e-15);
    EXPECT_LT(relative_error(el.j, central_differences(*linear, {v}, 1e-6)), 1e-9);
  }
}

TEST_F(PostureCostsTest, TorqueHingesMatchTheChainJacobianStatics) {
  // Efforts a tenth of the model's: random forces then exceed some limits and not others.
  ctx.effort *= 0.1;
  const auto cost = torque_cost(ctx, true);
  const int n = static_cast<int>(tree.num_actuated());
  ASSERT_EQ(cost->num_residuals(), n);
  int active = 0, inactive = 0;
  for (int trial = 0; trial < 3; ++trial) {
    const std::vector<Eigen::VectorXd> x = random_with_weights(0.05, 0.3);
    const Evaluation e = evaluate(*cost, x, true);
    // tau = dV/dq - J^T f with V = -m g . c: the joint columns of the chain Jacobians.
    const std::vector<Eigen::Isometry3d> poses = poses_of(x);
    const Eigen::Vector3d base_r = x[0].tail<3>();
    Eigen::MatrixXd jc(3, chain.num_params()), jp(3, chain.num_params());
    chain.com(poses, base_r, jc);
    Eigen::VectorXd tau =
        -jc.rightCols(n).transpose() * (tree.total_mass() * Eigen::Vector3d(0.0, 0.0, -9.81));
    for (std::size_t i = 0; i < ctx.contacts.size(); ++i) {
      const ContactData& c = ctx.contacts[i];
      for (int k = 0; k < 4; ++k) {
        const Eigen::Vector3d p = poses[c.link] * c.corners_in_link[static_cast<std::size_t>(k)];
        chain.point(poses, base_r, c.link, p, jp);
        tau -= jp.rightCols(n).transpose() * force_of(c, x[2 + i], k);
      }
    }
    for (int j = 0; j < n; ++j) {
      const double expected =
          config.weight_torque * std::max(0.0, std::abs(tau[j]) - ctx.effort[j]) / ctx.effort[j];
      EXPECT_NEAR(e.r[j], expected, 1e-7 * (1.0 + expected)) << "joint " << j;
      if (e.r[j] == 0.0) {
        ++inactive;
        EXPECT_EQ(e.j.row(j).cwiseAbs().maxCoeff(), 0.0) << "inactive hinge " << j;
      } else {
        ++active;
      }
    }
    // Active rows: the numeric Jacobian against differences with another step.
    const Eigen::MatrixXd fd = central_differences(*cost, x, 1e-5);
    for (int j = 0; j < n; ++j) {
      if (e.r[j] > 1e-3) {
        EXPECT_LT(relative_error(e.j.row(j), fd.row(j)), 1e-4) << "joint " << j;
      }
    }
  }
  // Not vacuous: both kinds of rows occurred.
  EXPECT_GT(active, 0);
  EXPECT_GT(inactive, 0);
}

TEST_F(PostureCostsTest, CollisionHingeOfTheSoleFollowsTheBaseHeight) {
  std::size_t foot = collisions.pairs().size();
  for (std::size_t i = 0; i < collisions.pairs().size(); ++i) {
    const CollisionPair& p = collisions.pairs()[i];
    if (!p.self && p.link == "LLEG_LINK5" && p.other_name == "floor") foot = i;
  }
  ASSERT_LT(foot, collisions.pairs().size()) << "no LLEG_LINK5 / floor pair";
  ctx.active_pairs = {foot};
  const auto cost = collision_cost(ctx, true);
  ASSERT_EQ(cost->num_residuals(), 1);
  // Half-sitting at the scene's base pose, raised so the sole's lowest box is `gap` above the
  // floor: the box geometry gives the distance.
  const Eigen::VectorXd q = model.half_sitting_vector();
  auto bottom = [&](const Eigen::VectorXd& base) {
    const std::vector<Eigen::Isometry3d> poses = poses_of({base, q});
    double z = std::numeric_limits<double>::infinity();
    for (const robot::CollisionShape& s : robot::collision_shapes(model, "LLEG_LINK5")) {
      const Eigen::Isometry3d w = poses[tree.link_index("LLEG_LINK5")] * s.origin;
      z = std::min(z, w.translation().z() - w.linear().row(2).cwiseAbs().dot(s.half_extents));
    }
    return z;
  };
  Eigen::VectorXd base(kBaseSize);
  base.head<3>() = scene.base_pose.translation();
  base.tail<3>() = rotation_vector(scene.base_pose.linear());
  for (double gap : {0.005, 0.012, 0.05}) {
    base[2] += gap - bottom(base);
    const Evaluation e = evaluate(*cost, {base, q}, true);
    const double expected = config.weight_collision * std::max(0.0, config.collision_margin - gap);
    EXPECT_NEAR(e.r[0], expected, config.weight_collision * 1e-6) << "gap " << gap;
    // Raising the base by dz raises the sole by dz: the active hinge falls by weight per metre.
    EXPECT_NEAR(e.j(0, 2), gap < config.collision_margin ? -config.weight_collision : 0.0,
                1e-3 * config.weight_collision)
        << "gap " << gap;
  }
}

TEST_F(PostureCostsTest, ProblemHoldsTheSelectedTermsInOrder) {
  std::vector<Eigen::VectorXd> x = random_with_weights(0.1, 0.2);
  std::vector<Eigen::VectorXd> w(x.begin() + 2, x.end());
  Eigen::VectorXd lower(x[1].size()), upper(x[1].size());
  for (std::size_t j = 0; j < model.actuated_joints.size(); ++j) {
    lower[static_cast<Eigen::Index>(j)] = model.joint(model.actuated_joints[j]).lower;
    upper[static_cast<Eigen::Index>(j)] = model.joint(model.actuated_joints[j]).upper;
  }
  const Eigen::VectorXd reference = model.half_sitting_vector();
  config.weight_base_yaw = 10.0;
  ctx.active_pairs = {0, 1};
  PostureProblemTerms terms;
  terms.lower = &lower;
  terms.upper = &upper;
  terms.reference = &reference;
  terms.loaded = {true, true, false};
  terms.collisions = true;
  terms.com_pull =
      ComPull{Eigen::Vector3d(0.0, 0.0, std::numeric_limits<double>::quiet_NaN()), 30.0};
  const int n = static_cast<int>(x[1].size());
  const int k = static_cast<int>(ctx.contacts.size());
  // Residual counts of: contacts, equilibrium, torques, collisions, CoM, yaw, posture, then k
  // regularizations (the main stages), or the regularizations first (the weight shift).
  const std::vector<int> main_order{6 * k, 6, n, 2, 2, 1, n, 16, 16, 16};
  for (bool first : {false, true}) {
    terms.regularization_first = first;
    ceres::Problem problem;
    build_posture_problem(ctx, terms, {x[0].data(), &x[1], &w}, problem);
    std::vector<ceres::ResidualBlockId> blocks;
    problem.GetResidualBlocks(&blocks);
    std::vector<int> sizes;
    for (ceres::ResidualBlockId b : blocks) {
      sizes.push_back(problem.GetCostFunctionForResidualBlock(b)->num_residuals());
    }
    std::vector<int> expected = main_order;
    if (first) std::rotate(expected.begin(), expected.end() - k, expected.end());
    EXPECT_EQ(sizes, expected) << "regularization_first " << first;
    EXPECT_EQ(problem.NumParameterBlocks(), 2 + k);
    EXPECT_TRUE(problem.IsParameterBlockConstant(w[2].data()));
    EXPECT_FALSE(problem.IsParameterBlockConstant(w[0].data()));
    EXPECT_EQ(problem.GetParameterLowerBound(x[1].data(), 3), lower[3]);
    EXPECT_EQ(problem.GetParameterUpperBound(x[1].data(), 3), upper[3]);
  }
  // Sizes that disagree with the context are errors naming the block.
  std::vector<Eigen::VectorXd> two(w.begin(), w.begin() + 2);
  ceres::Problem problem;
  try {
    build_posture_problem(ctx, terms, {x[0].data(), &x[1], &two}, problem);
    ADD_FAILURE() << "two weight blocks for three contacts accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("weights has 2 entries, expected 3"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace mindstep::planner::costs
