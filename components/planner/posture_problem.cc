#include "planner/posture_problem.h"

#include <stdexcept>
#include <string>

namespace mindstep::planner::costs {

namespace {

void check_size(const char* what, Eigen::Index size, Eigen::Index expected) {
  if (size != expected) {
    throw std::invalid_argument(std::string("build_posture_problem: ") + what + " has " +
                                std::to_string(size) + " entries, expected " +
                                std::to_string(expected));
  }
}

void add_regularization(const SolveContext& ctx, const PostureParameters& x,
                        ceres::Problem& problem) {
  for (Eigen::VectorXd& wc : *x.weights) {
    problem.AddResidualBlock(linear_cost(ctx.config->weight_force_regularization,
                                         Eigen::VectorXd::Zero(kWeightsPerContact))
                                 .release(),
                             nullptr, wc.data());
  }
}

}  // namespace

void build_posture_problem(const SolveContext& ctx, const PostureProblemTerms& terms,
                           const PostureParameters& x, ceres::Problem& problem) {
  if (terms.lower == nullptr || terms.upper == nullptr || terms.reference == nullptr ||
      x.base == nullptr || x.joints == nullptr || x.weights == nullptr) {
    throw std::invalid_argument(
        "build_posture_problem: bounds, reference and every parameter block are required");
  }
  const auto n = static_cast<Eigen::Index>(ctx.tree->num_actuated());
  check_size("joints", x.joints->size(), n);
  check_size("lower", terms.lower->size(), n);
  check_size("upper", terms.upper->size(), n);
  check_size("reference", terms.reference->size(), n);
  const auto k = static_cast<Eigen::Index>(ctx.contacts.size());
  check_size("weights", static_cast<Eigen::Index>(x.weights->size()), k);
  if (!terms.loaded.empty()) {
    check_size("loaded", static_cast<Eigen::Index>(terms.loaded.size()), k);
  }
  const PostureGeneratorConfig& config = *ctx.config;
  double* q = x.joints->data();
  problem.AddParameterBlock(x.base, kBaseSize);
  problem.AddParameterBlock(q, static_cast<int>(n));
  for (Eigen::Index j = 0; j < n; ++j) {
    problem.SetParameterLowerBound(q, static_cast<int>(j), (*terms.lower)[j]);
    problem.SetParameterUpperBound(q, static_cast<int>(j), (*terms.upper)[j]);
  }
  std::vector<double*> blocks{x.base, q};
  for (std::size_t i = 0; i < x.weights->size(); ++i) {
    Eigen::VectorXd& wc = (*x.weights)[i];
    check_size("a contact's weights", wc.size(), kWeightsPerContact);
    problem.AddParameterBlock(wc.data(), kWeightsPerContact);
    if (!terms.loaded.empty() && !terms.loaded[i]) {
      problem.SetParameterBlockConstant(wc.data());
    }
    blocks.push_back(wc.data());
  }
  if (terms.regularization_first) {
    add_regularization(ctx, x, problem);
  }
  const SolveContext& contact_ctx = terms.contact_context != nullptr ? *terms.contact_context : ctx;
  problem.AddResidualBlock(
      contact_cost(contact_ctx, config.analytic_jacobians, config.central_differences).release(),
      nullptr, {x.base, q});
  problem.AddResidualBlock(
      equilibrium_cost(ctx, config.analytic_jacobians, config.central_differences).release(),
      nullptr, blocks);
  problem.AddResidualBlock(torque_cost(ctx, config.central_differences).release(), nullptr, blocks);
  if (terms.collisions && !ctx.active_pairs.empty()) {
    problem.AddResidualBlock(collision_cost(ctx, config.central_differences).release(), nullptr,
                             {x.base, q});
  }
  if (terms.com_pull) {
    problem.AddResidualBlock(
        com_pull_cost(ctx, terms.com_pull->target, terms.com_pull->weight).release(), nullptr,
        {x.base, q});
  }
  if (config.weight_base_yaw > 0.0) {
    problem.AddResidualBlock(base_yaw_cost(config.weight_base_yaw, terms.reference_yaw).release(),
                             nullptr, x.base);
  }
  if (config.weight_posture > 0.0) {
    problem.AddResidualBlock(linear_cost(config.weight_posture, *terms.reference).release(),
                             nullptr, q);
  }
  if (!terms.regularization_first) {
    add_regularization(ctx, x, problem);
  }
}

}  // namespace mindstep::planner::costs
