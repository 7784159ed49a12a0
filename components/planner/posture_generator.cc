#include "planner/posture_generator.h"

#include <ceres/ceres.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <set>
#include <stdexcept>

#include "planner/friction_cone.h"
#include "planner/posture_costs.h"
#include "planner/posture_problem.h"

namespace mindstep::planner {

using costs::ContactData;
using costs::kBaseSize;
using costs::kEdgesPerCorner;
using costs::kWeightsPerContact;
using costs::SolveContext;

namespace {

ceres::Solver::Options solver_options(const PostureGeneratorConfig& config) {
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_QR;
  options.max_num_iterations = config.max_iterations;
  options.function_tolerance = config.function_tolerance;
  options.gradient_tolerance = 1e-12;
  options.parameter_tolerance = 1e-12;
  options.logging_type = ceres::SILENT;
  options.num_threads = 1;
  return options;
}

/// Solves one stage, adding its iterations and its brief report (between `before` and `after`).
void run_stage(const ceres::Solver::Options& options, ceres::Problem& problem,
               const std::string& before, const std::string& after, PostureResult& result) {
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  result.iterations += static_cast<int>(summary.iterations.size());
  result.solver_report += before + summary.BriefReport() + after;
}

/// The CoM over the area-weighted centroid of the loaded contacts' placements (a remove state:
/// over the sole that stays; a palm on a rail next to a sole counts for its small area, so the
/// CoM is not pulled sideways onto the hand), z NaN; `com_target` instead when given.
Eigen::Vector3d com_pull_target(const robot::RobotModel& model,
                                const std::vector<Contact>& contacts,
                                const std::vector<bool>& loaded, const SolveContext& ctx,
                                bool shifting, const std::optional<Eigen::Vector3d>& com_target) {
  Eigen::Vector3d target(0.0, 0.0, std::numeric_limits<double>::quiet_NaN());
  double area = 0.0;
  for (std::size_t i = 0; shifting && i < ctx.contacts.size(); ++i) {
    if (loaded[i]) {
      const robot::ContactSurface& rs = model.surface(contacts[i].robot_surface);
      const double a = rs.half_x * rs.half_y;
      target.head<2>() += a * ctx.contacts[i].target.translation().head<2>();
      area += a;
    }
  }
  if (area > 0.0) target.head<2>() /= area;
  if (com_target) target = *com_target;
  return target;
}

/// The weight shift of a remove state, as the controller performs it: every contact still
/// loaded, the CoM pulled over `target`. Solved directly, the unloaded contact's zero force makes
/// the equilibrium residual large all the way from the parent's posture (the stair: 0.45 m of
/// CoM travel, the rear foot on the floor), and LM settles in a local minimum that trades the
/// contacts against it (feet 4-7 cm off, 5-15 N·m unbalanced); with every contact loaded, the
/// equilibrium holds along the whole shift. A weaker pull (weight_com_hold) stays on in the
/// stages after it: among balanced postures it prefers the CoM well inside the support, traded
/// against the reference posture (at the full pull the stair's posture crouches to a 2 rad knee
/// to put the CoM on the sole centre). `terms` gives the bounds and references; moves `base`
/// and `q`.
void shift_weight(const SolveContext& ctx, costs::PostureProblemTerms terms,
                  const ceres::Solver::Options& options, const Eigen::Vector3d& target,
                  double* base, Eigen::VectorXd& q, PostureResult& result) {
  const PostureGeneratorConfig& config = *ctx.config;
  const std::size_t k = ctx.contacts.size();
  std::vector<Eigen::VectorXd> w_all(
      k, Eigen::VectorXd::Constant(kWeightsPerContact,
                                   std::sqrt(1.0 / (kWeightsPerContact * static_cast<double>(k)))));
  // Contacts softened for the shift: with stiff contact penalties the pull crawls along a
  // narrow valley (the stair from double support: 200 LM iterations for half the way); the
  // stages after it restore them from a posture that is already balanced.
  PostureGeneratorConfig soft = config;
  soft.weight_position *= config.shift_contact_scale;
  soft.weight_orientation *= config.shift_contact_scale;
  SolveContext soft_ctx = ctx;
  soft_ctx.config = &soft;
  terms.loaded.clear();
  terms.contact_context = &soft_ctx;
  terms.collisions = false;
  terms.com_pull = costs::ComPull{target, config.weight_com_shift};
  terms.regularization_first = true;
  ceres::Problem problem;
  costs::build_posture_problem(ctx, terms, {base, &q, &w_all}, problem);
  run_stage(options, problem, "weight shift: ", "; ", result);
}

}  // namespace

void PostureGeneratorConfig::validate() const {
  auto positive = [](const char* field, double v) {
    if (!(v > 0.0) || !std::isfinite(v)) {
      throw std::invalid_argument(std::string("PostureGeneratorConfig.") + field + " = " +
                                  std::to_string(v) + ": expected a finite value > 0");
    }
  };
  auto nonnegative = [](const char* field, double v) {
    if (!(v >= 0.0) || !std::isfinite(v)) {
      throw std::invalid_argument(std::string("PostureGeneratorConfig.") + field + " = " +
                                  std::to_string(v) + ": expected a finite value >= 0");
    }
  };
  nonnegative("collision_margin", collision_margin);
  nonnegative("support_margin", support_margin);
  positive("weight_position", weight_position);
  positive("weight_orientation", weight_orientation);
  positive("weight_equilibrium", weight_equilibrium);
  positive("weight_torque", weight_torque);
  positive("weight_collision", weight_collision);
  positive("weight_com_shift", weight_com_shift);
  positive("shift_contact_scale", shift_contact_scale);
  nonnegative("weight_com_hold", weight_com_hold);
  nonnegative("weight_posture", weight_posture);
  nonnegative("weight_base_yaw", weight_base_yaw);
  positive("weight_force_regularization", weight_force_regularization);
  if (max_iterations < 1) {
    throw std::invalid_argument("PostureGeneratorConfig.max_iterations = " +
                                std::to_string(max_iterations) + ": expected >= 1");
  }
  positive("function_tolerance", function_tolerance);
  positive("tolerance_position", tolerance_position);
  positive("tolerance_orientation", tolerance_orientation);
  positive("tolerance_force", tolerance_force);
  positive("tolerance_moment", tolerance_moment);
  positive("tolerance_torque", tolerance_torque);
  nonnegative("tolerance_penetration", tolerance_penetration);
}

PostureGenerator::PostureGenerator(const robot::RobotModel& model, const robot::Scene& scene,
                                   PostureGeneratorConfig config)
    : model_(model),
      scene_(scene),
      config_(config),
      tree_(model),
      torques_(model, tree_),
      collisions_(model, scene, tree_),
      chain_(model, tree_) {
  config_.validate();
  const std::size_t n = model.actuated_joints.size();
  lower_.resize(static_cast<Eigen::Index>(n));
  upper_.resize(lower_.size());
  effort_.resize(lower_.size());
  for (std::size_t j = 0; j < n; ++j) {
    const robot::JointInfo& info = model.joint(model.actuated_joints[j]);
    const auto idx = static_cast<Eigen::Index>(j);
    lower_[idx] = info.lower;
    upper_[idx] = info.upper;
    if (!(info.effort > 0.0)) {
      throw std::invalid_argument("PostureGenerator: joint '" + info.name + "' has effort limit " +
                                  std::to_string(info.effort) + ", expected > 0");
    }
    effort_[idx] = info.effort;
  }
  reference_ = model.half_sitting_vector();
}

Posture PostureGenerator::reference() const { return {scene_.base_pose, reference_}; }

std::vector<std::size_t> PostureGenerator::active_pairs(
    const std::vector<Contact>& contacts) const {
  std::set<std::pair<std::string, std::string>> touching;  // (link, scene body)
  for (const Contact& c : contacts) {
    touching.insert({model_.surface(c.robot_surface).frame, scene_.surface(c.scene_surface).frame});
  }
  std::vector<std::size_t> active;
  const auto& pairs = collisions_.pairs();
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    if (pairs[i].self || touching.count({pairs[i].link, pairs[i].other_name}) == 0) {
      active.push_back(i);
    }
  }
  return active;
}

PostureResult PostureGenerator::solve(const std::vector<Contact>& contacts) const {
  return solve(contacts, reference());
}

PostureResult PostureGenerator::solve(const std::vector<Contact>& contacts,
                                      const Posture& initial) const {
  return solve(contacts, initial, std::vector<bool>(contacts.size(), true));
}

SolveContext PostureGenerator::context(const std::vector<Contact>& contacts) const {
  SolveContext ctx;
  ctx.tree = &tree_;
  ctx.torques = &torques_;
  ctx.collisions = &collisions_;
  ctx.config = &config_;
  ctx.chain = &chain_;
  ctx.contacts = costs::resolve_contacts(model_, scene_, tree_, contacts, config_.support_margin);
  ctx.active_pairs = active_pairs(contacts);
  ctx.effort = effort_;
  ctx.weight = tree_.total_mass() * 9.81;
  return ctx;
}

void PostureGenerator::assemble(const std::vector<Contact>& contacts, const SolveContext& ctx,
                                const double* base, const Eigen::VectorXd& q,
                                const std::vector<Eigen::VectorXd>& w,
                                PostureResult& result) const {
  result.forces.clear();
  result.posture.base = costs::base_from_params(base);
  result.posture.joints = q;
  const double weight = ctx.weight;
  for (std::size_t i = 0; i < ctx.contacts.size(); ++i) {
    const ContactData& c = ctx.contacts[i];
    for (std::size_t corner = 0; corner < 4; ++corner) {
      CornerForce cf;
      cf.contact = i;
      cf.link = c.link;
      for (std::size_t e = 0; e < kEdgesPerCorner; ++e) {
        const double s = w[i][static_cast<Eigen::Index>(corner * kEdgesPerCorner + e)];
        cf.force += weight * s * s * c.edges[e];
      }
      result.forces.push_back(cf);
    }
  }
  std::vector<Eigen::Isometry3d> poses(tree_.num_links());
  tree_.forward(result.posture.base, q, poses);
  for (std::size_t i = 0; i < result.forces.size(); ++i) {
    CornerForce& cf = result.forces[i];
    cf.point = poses[cf.link] * ctx.contacts[cf.contact].corners_in_link[i % 4];
  }
  result.residuals = evaluate(contacts, result.posture, result.forces);
  result.torques.resize(q.size());
  std::vector<PointForce> pf;
  for (const CornerForce& cf : result.forces) {
    pf.push_back({cf.link, cf.point, cf.force});
  }
  torques_.compute(poses, pf, result.torques);
  const PostureResiduals& r = result.residuals;
  result.feasible = r.contact_position <= config_.tolerance_position &&
                    r.contact_orientation <= config_.tolerance_orientation &&
                    r.equilibrium_force <= config_.tolerance_force &&
                    r.equilibrium_moment <= config_.tolerance_moment &&
                    r.friction_violation <= config_.tolerance_force && r.joint_limit <= 1e-9 &&
                    r.torque_limit <= config_.tolerance_torque &&
                    r.min_distance >= -config_.tolerance_penetration;
}

PostureResult PostureGenerator::solve(const std::vector<Contact>& contacts, const Posture& initial,
                                      const std::vector<bool>& loaded, bool shift_weight_first,
                                      const std::optional<Eigen::Vector3d>& com_target) const {
  if (loaded.size() != contacts.size()) {
    throw std::invalid_argument("PostureGenerator::solve: 'loaded' has " +
                                std::to_string(loaded.size()) + " entries for " +
                                std::to_string(contacts.size()) + " contacts");
  }
  if (!contacts.empty() && std::find(loaded.begin(), loaded.end(), true) == loaded.end()) {
    throw std::invalid_argument(
        "PostureGenerator::solve: no loaded contact, nothing could hold the robot");
  }
  const auto start = std::chrono::steady_clock::now();
  const int n = static_cast<int>(tree_.num_actuated());
  if (initial.joints.size() != n) {
    throw std::invalid_argument("PostureGenerator::solve: initial joints have " +
                                std::to_string(initial.joints.size()) + " entries, expected " +
                                std::to_string(n));
  }
  const SolveContext ctx = context(contacts);
  const std::size_t k = ctx.contacts.size();

  std::array<double, kBaseSize> base{};
  Eigen::Map<Eigen::Vector3d>(base.data()) = initial.base.translation();
  Eigen::Map<Eigen::Vector3d>(base.data() + 3) = costs::rotation_vector(initial.base.linear());
  Eigen::VectorXd q = initial.joints.cwiseMax(lower_).cwiseMin(upper_);
  const Eigen::Vector3d scene_x = scene_.base_pose.linear().col(0);
  costs::PostureProblemTerms terms;
  terms.lower = &lower_;
  terms.upper = &upper_;
  terms.reference = &reference_;
  terms.reference_yaw = std::atan2(scene_x.y(), scene_x.x());
  terms.loaded = loaded;
  // Edge weights are squares of the parameters: nonnegative by construction. (Ceres' projection
  // of LM steps onto bounds stalls when most of the 16 weights per contact sit at zero.) Start
  // with the weight shared evenly over all edges.
  const auto num_loaded = static_cast<double>(std::count(loaded.begin(), loaded.end(), true));
  std::vector<Eigen::VectorXd> w(
      k, Eigen::VectorXd::Constant(kWeightsPerContact,
                                   std::sqrt(1.0 / (kWeightsPerContact * num_loaded))));
  for (std::size_t i = 0; i < k; ++i) {
    if (!loaded[i]) {
      w[i].setZero();  // held constant by the problem: an unloaded contact exerts no force
    }
  }
  const ceres::Solver::Options options = solver_options(config_);

  PostureResult result;
  const bool shifting = shift_weight_first && num_loaded < static_cast<double>(k);
  const Eigen::Vector3d target =
      com_pull_target(model_, contacts, loaded, ctx, shifting, com_target);
  if (shifting) {
    shift_weight(ctx, terms, options, target, base.data(), q, result);
  }
  if ((shifting || com_target.has_value()) && config_.weight_com_hold > 0.0) {
    terms.com_pull = costs::ComPull{target, config_.weight_com_hold};
  }

  bool assembled = false;
  // Stage 1 reaches the contacts and equilibrium; stage 2 adds the collision hinges, whose
  // signed-distance gradients are only informative near a sensible posture.
  for (int stage = 0; stage < 3; ++stage) {
    terms.collisions = stage >= 1;
    ceres::Problem problem;
    costs::build_posture_problem(ctx, terms, {base.data(), &q, &w}, problem);
    run_stage(options, problem,
              stage == 0 ? "stage 1: " : "; stage " + std::to_string(stage + 1) + ": ", "", result);
    if (config_.stop_when_feasible) {
      // Done once feasible with no collision hinge active: the later stages would only trade
      // the reference-posture term against hinges that are all zero.
      assemble(contacts, ctx, base.data(), q, w, result);
      assembled = true;
      if (result.feasible &&
          (stage >= 1 || result.residuals.min_distance >= config_.collision_margin)) {
        break;
      }
      assembled = stage == 2;
    }
  }

  if (!assembled) {
    assemble(contacts, ctx, base.data(), q, w, result);
  }
  result.solve_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

void PostureGenerator::smooth_residuals(const std::vector<Contact>& contacts,
                                        const Eigen::VectorXd& x, Eigen::VectorXd& residuals,
                                        Eigen::MatrixXd* jacobian) const {
  const SolveContext ctx = context(contacts);
  const int n = static_cast<int>(tree_.num_actuated());
  const int k = static_cast<int>(ctx.contacts.size());
  const int num_x = kBaseSize + n + kWeightsPerContact * k;
  if (x.size() != num_x) {
    throw std::invalid_argument("PostureGenerator::smooth_residuals: x has " +
                                std::to_string(x.size()) + " entries, expected " +
                                std::to_string(num_x));
  }
  std::vector<const double*> blocks{x.data(), x.data() + kBaseSize};
  for (int i = 0; i < k; ++i) {
    blocks.push_back(x.data() + kBaseSize + n + kWeightsPerContact * i);
  }
  residuals.resize(6 * k + 6);
  if (jacobian != nullptr) {
    jacobian->setZero(6 * k + 6, num_x);
  }
  const std::unique_ptr<ceres::CostFunction> costs[2] = {
      costs::contact_cost(ctx, config_.analytic_jacobians, config_.central_differences),
      costs::equilibrium_cost(ctx, config_.analytic_jacobians, config_.central_differences)};
  int row = 0;
  for (const auto& cost : costs) {
    const int m = cost->num_residuals();
    const auto& sizes = cost->parameter_block_sizes();
    std::vector<costs::RowMajor> jac_blocks;
    std::vector<double*> jac_ptrs;
    for (int size : sizes) {
      jac_blocks.emplace_back(m, size);
    }
    for (costs::RowMajor& b : jac_blocks) {
      jac_ptrs.push_back(b.data());
    }
    cost->Evaluate(blocks.data(), residuals.data() + row,
                   jacobian != nullptr ? jac_ptrs.data() : nullptr);
    if (jacobian != nullptr) {
      int col = 0;
      for (std::size_t b = 0; b < sizes.size(); ++b) {
        jacobian->block(row, col, m, sizes[b]) = jac_blocks[b];
        col += sizes[b];
      }
    }
    row += m;
  }
}

PostureResiduals PostureGenerator::evaluate(const std::vector<Contact>& contacts,
                                            const Posture& posture,
                                            const std::vector<CornerForce>& forces) const {
  const std::vector<ContactData> data =
      costs::resolve_contacts(model_, scene_, tree_, contacts, config_.support_margin);
  if (posture.joints.size() != static_cast<Eigen::Index>(tree_.num_actuated())) {
    throw std::invalid_argument("PostureGenerator::evaluate: joints have " +
                                std::to_string(posture.joints.size()) + " entries, expected " +
                                std::to_string(tree_.num_actuated()));
  }
  std::vector<Eigen::Isometry3d> poses(tree_.num_links());
  tree_.forward(posture.base, posture.joints, poses);
  PostureResiduals r;
  for (const ContactData& c : data) {
    const Eigen::Isometry3d actual = poses[c.link] * c.surface_in_link;
    r.contact_position =
        std::max(r.contact_position, (actual.translation() - c.target.translation()).norm());
    r.contact_orientation =
        std::max(r.contact_orientation,
                 costs::rotation_vector(c.target.linear().transpose() * actual.linear()).norm());
  }
  const Eigen::Vector3d com = tree_.center_of_mass(poses);
  Eigen::Vector3d f_sum = tree_.total_mass() * Eigen::Vector3d(0.0, 0.0, -9.81);
  Eigen::Vector3d m_sum = Eigen::Vector3d::Zero();
  std::vector<PointForce> pf;
  for (const CornerForce& cf : forces) {
    if (cf.contact >= data.size()) {
      throw std::invalid_argument("PostureGenerator::evaluate: force of contact " +
                                  std::to_string(cf.contact) + ", only " +
                                  std::to_string(data.size()) + " contacts");
    }
    f_sum += cf.force;
    m_sum += (cf.point - com).cross(cf.force);
    const ContactData& c = data[cf.contact];
    r.friction_violation =
        std::max(r.friction_violation, friction_cone_violation(cf.force, c.normal, c.mu));
    pf.push_back({cf.link, cf.point, cf.force});
  }
  r.equilibrium_force = f_sum.norm();
  r.equilibrium_moment = m_sum.norm();
  for (Eigen::Index j = 0; j < posture.joints.size(); ++j) {
    r.joint_limit =
        std::max({r.joint_limit, lower_[j] - posture.joints[j], posture.joints[j] - upper_[j]});
  }
  Eigen::VectorXd tau(posture.joints.size());
  torques_.compute(poses, pf, tau);
  for (Eigen::Index j = 0; j < tau.size(); ++j) {
    r.torque_limit = std::max(r.torque_limit, std::abs(tau[j]) - effort_[j]);
  }
  r.min_distance = std::numeric_limits<double>::infinity();
  for (std::size_t i : active_pairs(contacts)) {
    const double d = collisions_.distance(i, poses);
    if (d < r.min_distance) {
      r.min_distance = d;
      const CollisionPair& p = collisions_.pairs()[i];
      r.closest_pair = p.link + " / " + p.other_name;
    }
  }
  return r;
}

}  // namespace mindstep::planner
