#include "planner/posture_costs.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>
#include <string>

#include "planner/finite_diff_cost.h"
#include "planner/friction_cone.h"

namespace mindstep::planner::costs {

Eigen::Isometry3d base_from_params(const double* x) {
  const Eigen::Vector3d r(x[3], x[4], x[5]);
  const double angle = r.norm();
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.translation() = Eigen::Vector3d(x[0], x[1], x[2]);
  if (angle > 0.0) {
    base.linear() = Eigen::AngleAxisd(angle, r / angle).toRotationMatrix();
  }
  return base;
}

Eigen::Vector3d rotation_vector(const Eigen::Matrix3d& r) {
  Eigen::Quaterniond q(r);
  if (q.w() < 0.0) {
    q.coeffs() = -q.coeffs();
  }
  const double s = q.vec().norm();
  if (s < 1e-12) {
    return 2.0 * q.vec();
  }
  return 2.0 * std::atan2(s, q.w()) / s * q.vec();
}

/// Corner force of edge-weight parameters s (force = m g * sum s_e² * edge_e).
Eigen::Vector3d corner_force(const ContactData& c, const double* s, double weight) {
  Eigen::Vector3d f = Eigen::Vector3d::Zero();
  for (int e = 0; e < kEdgesPerCorner; ++e) {
    f += s[e] * s[e] * c.edges[static_cast<std::size_t>(e)];
  }
  return weight * f;
}

namespace {

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d s;
  s << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return s;
}

/// Kinematics workspace of one cost function (Ceres evaluates them sequentially, one thread).
class Kinematics {
 public:
  explicit Kinematics(const SolveContext& ctx)
      : ctx_(ctx), poses_(ctx.tree->num_links()), q_(ctx.tree->num_actuated()) {}
  const std::vector<Eigen::Isometry3d>& update(const double* base, const double* joints) {
    q_ = Eigen::Map<const Eigen::VectorXd>(joints, q_.size());
    ctx_.tree->forward(base_from_params(base), q_, poses_);
    return poses_;
  }

 private:
  const SolveContext& ctx_;
  std::vector<Eigen::Isometry3d> poses_;
  Eigen::VectorXd q_;
};

/// Parameter block sizes of the costs that see the forces: base, joints, each contact's weights.
std::vector<int> equilibrium_blocks(const SolveContext& ctx) {
  std::vector<int> sizes{kBaseSize, static_cast<int>(ctx.tree->num_actuated())};
  sizes.resize(2 + ctx.contacts.size(), kWeightsPerContact);
  return sizes;
}

/// Writes rows [row, row + rows.rows()) of a (base, joints) Jacobian into Ceres' row-major blocks.
void scatter_rows(const Eigen::MatrixXd& rows, int row, int num_joints, double** jac) {
  const auto m = rows.rows();
  if (jac[0] != nullptr) {
    Eigen::Map<RowMajor>(jac[0] + row * kBaseSize, m, kBaseSize) = rows.leftCols(kBaseSize);
  }
  if (jac[1] != nullptr) {
    Eigen::Map<RowMajor>(jac[1] + row * num_joints, m, num_joints) = rows.rightCols(num_joints);
  }
}

/// Contact placement: per contact 3 position + 3 orientation residuals in the target frame, with
/// the analytic Jacobian: d(position) = Rt^T Jp, d(log(Rt^T R)) = Jl^-1(e) Rt^T Jw.
class ContactCost : public ceres::CostFunction {
 public:
  explicit ContactCost(const SolveContext& c)
      : ctx_(c),
        kin_(c),
        n_(static_cast<int>(c.tree->num_actuated())),
        jp_(3, c.chain->num_params()),
        jw_(3, c.chain->num_params()),
        rows_(6, c.chain->num_params()) {
    set_num_residuals(static_cast<int>(6 * c.contacts.size()));
    *mutable_parameter_block_sizes() = {kBaseSize, n_};
  }
  bool Evaluate(double const* const* x, double* r, double** jac) const override {
    const auto& poses = kin_.update(x[0], x[1]);
    const Eigen::Vector3d base_r(x[0][3], x[0][4], x[0][5]);
    const double wp = ctx_.config->weight_position, wo = ctx_.config->weight_orientation;
    for (std::size_t i = 0; i < ctx_.contacts.size(); ++i) {
      const ContactData& c = ctx_.contacts[i];
      const Eigen::Isometry3d actual = poses[c.link] * c.surface_in_link;
      const Eigen::Matrix3d rt = c.target.linear().transpose();
      const Eigen::Vector3d dp = rt * (actual.translation() - c.target.translation());
      const Eigen::Vector3d dr = rotation_vector(rt * actual.linear());
      Eigen::Map<Eigen::Vector3d>(r + 6 * i) = wp * dp;
      Eigen::Map<Eigen::Vector3d>(r + 6 * i + 3) = wo * dr;
      if (jac != nullptr) {
        ctx_.chain->point(poses, base_r, c.link, actual.translation(), jp_);
        ctx_.chain->angular(poses, base_r, c.link, jw_);
        rows_.topRows<3>() = wp * rt * jp_;
        rows_.bottomRows<3>() = wo * so3_left_jacobian_inverse(dr) * rt * jw_;
        scatter_rows(rows_, static_cast<int>(6 * i), n_, jac);
      }
    }
    return true;
  }

 private:
  const SolveContext& ctx_;
  mutable Kinematics kin_;
  int n_;
  mutable Eigen::MatrixXd jp_, jw_, rows_;
};

/// Static equilibrium: 6 residuals, the wrench of gravity and the corner forces about the CoM,
/// normalized by m g. Parameters: base, joints, then the edge-weight parameters of each contact.
/// Analytic Jacobian: d(sum (p_k - c) x f_k) = -sum [f_k]x (Jp_k - Jc) dx + (p_k - c) x df_k.
class EquilibriumCost : public ceres::CostFunction {
 public:
  explicit EquilibriumCost(const SolveContext& c)
      : ctx_(c),
        kin_(c),
        n_(static_cast<int>(c.tree->num_actuated())),
        jc_(3, c.chain->num_params()),
        jp_(3, c.chain->num_params()),
        jm_(3, c.chain->num_params()) {
    set_num_residuals(6);
    *mutable_parameter_block_sizes() = equilibrium_blocks(c);
  }
  bool Evaluate(double const* const* x, double* r, double** jac) const override {
    const auto& poses = kin_.update(x[0], x[1]);
    const Eigen::Vector3d base_r(x[0][3], x[0][4], x[0][5]);
    const Eigen::Vector3d com = ctx_.tree->center_of_mass(poses);
    const double we = ctx_.config->weight_equilibrium / ctx_.weight;
    Eigen::Vector3d f_sum = ctx_.tree->total_mass() * ctx_.gravity;
    Eigen::Vector3d m_sum = Eigen::Vector3d::Zero();
    const bool kinematic_jac = jac != nullptr && (jac[0] != nullptr || jac[1] != nullptr);
    if (kinematic_jac) {
      ctx_.chain->com(poses, base_r, jc_);
      jm_.setZero();
    }
    Eigen::Vector3d f_total_loaded = Eigen::Vector3d::Zero();  // sum of f_k, for the CoM term
    for (std::size_t i = 0; i < ctx_.contacts.size(); ++i) {
      const ContactData& c = ctx_.contacts[i];
      const double* w = x[2 + i];
      double* jw = jac != nullptr ? jac[2 + i] : nullptr;
      for (int k = 0; k < 4; ++k) {
        const Eigen::Vector3d p = poses[c.link] * c.corners_in_link[static_cast<std::size_t>(k)];
        const double* s = w + k * kEdgesPerCorner;
        const Eigen::Vector3d f = corner_force(c, s, ctx_.weight);
        f_sum += f;
        m_sum += (p - com).cross(f);
        if (jw != nullptr) {
          for (int e = 0; e < kEdgesPerCorner; ++e) {
            const Eigen::Vector3d df =
                2.0 * ctx_.weight * s[e] * c.edges[static_cast<std::size_t>(e)];
            const Eigen::Vector3d dm = (p - com).cross(df);
            const int col = k * kEdgesPerCorner + e;
            for (int row = 0; row < 3; ++row) {
              jw[row * kWeightsPerContact + col] = we * df[row];
              jw[(row + 3) * kWeightsPerContact + col] = we * dm[row];
            }
          }
        }
        if (kinematic_jac && f.squaredNorm() > 0.0) {
          ctx_.chain->point(poses, base_r, c.link, p, jp_);
          // d(p x f) = -[f]x dp, summed; the CoM part once below with the total force.
          jm_.noalias() -= skew(f) * jp_;
          f_total_loaded += f;
        }
      }
    }
    Eigen::Map<Eigen::Vector3d>{r} = we * f_sum;
    Eigen::Map<Eigen::Vector3d>(r + 3) = we * m_sum;  // per m g · 1 m
    if (kinematic_jac) {
      jm_.noalias() += skew(f_total_loaded) * jc_;  // -(-[F]x Jc)
      Eigen::MatrixXd rows = Eigen::MatrixXd::Zero(6, jm_.cols());
      rows.bottomRows<3>() = we * jm_;
      scatter_rows(rows, 0, n_, jac);
    }
    return true;
  }

 private:
  const SolveContext& ctx_;
  mutable Kinematics kin_;
  int n_;
  mutable Eigen::MatrixXd jc_, jp_, jm_;
};

/// Torque-limit hinges (one per actuated joint, normalized by its effort). Parameters as
/// EquilibriumCost. Numeric Jacobian (FiniteDiffCost).
struct TorqueFunctor {
  explicit TorqueFunctor(const SolveContext& c)
      : ctx(c), kin(c), forces(4 * c.contacts.size()), tau(c.tree->num_actuated()) {}
  bool operator()(double const* const* x, double* r) const {
    const auto& poses = kin.update(x[0], x[1]);
    for (std::size_t i = 0; i < ctx.contacts.size(); ++i) {
      const ContactData& c = ctx.contacts[i];
      for (int k = 0; k < 4; ++k) {
        PointForce& pf = forces[4 * i + static_cast<std::size_t>(k)];
        pf.link = c.link;
        pf.point = poses[c.link] * c.corners_in_link[static_cast<std::size_t>(k)];
        pf.force = corner_force(c, x[2 + i] + k * kEdgesPerCorner, ctx.weight);
      }
    }
    ctx.torques->compute(poses, forces, tau);
    for (Eigen::Index j = 0; j < tau.size(); ++j) {
      const double excess = std::max(0.0, std::abs(tau[j]) - ctx.effort[j]);
      r[j] = ctx.config->weight_torque * excess / ctx.effort[j];
    }
    return true;
  }
  const SolveContext& ctx;
  mutable Kinematics kin;
  mutable std::vector<PointForce> forces;
  mutable Eigen::VectorXd tau;
  const std::vector<char>* rows = nullptr;  // unused: every torque needs the whole sweep
};

/// Collision hinges: weight * max(0, margin - d) per active pair.
struct CollisionFunctor {
  explicit CollisionFunctor(const SolveContext& c) : ctx(c), kin(c) {}
  bool operator()(double const* const* x, double* r) const {
    const auto& poses = kin.update(x[0], x[1]);
    const double margin = ctx.config->collision_margin;
    for (std::size_t i = 0; i < ctx.active_pairs.size(); ++i) {
      if (rows != nullptr && (*rows)[i] == 0) {
        r[i] = 0.0;  // a hinge inactive at x: its Jacobian row is zero, no distance needed
        continue;
      }
      const double d = ctx.collisions->distance(ctx.active_pairs[i], poses, margin);
      r[i] = ctx.config->weight_collision * std::max(0.0, margin - d);
    }
    return true;
  }
  const SolveContext& ctx;
  mutable Kinematics kin;
  const std::vector<char>* rows = nullptr;  // when set, only these rows are evaluated
};

/// The weight-shift pull: weight * (horizontal CoM - target), and the height's when the target's
/// z is finite; analytic Jacobian (chain_jacobian.h).
class ComPullCost : public ceres::CostFunction {
 public:
  ComPullCost(const SolveContext& c, Eigen::Vector3d target, double weight)
      : ctx_(c),
        kin_(c),
        n_(static_cast<int>(c.tree->num_actuated())),
        target_(target),
        rows_(std::isfinite(target.z()) ? 3 : 2),
        weight_(weight),
        jc_(3, c.chain->num_params()) {
    set_num_residuals(rows_);
    *mutable_parameter_block_sizes() = {kBaseSize, n_};
  }
  bool Evaluate(double const* const* x, double* r, double** jac) const override {
    const auto& poses = kin_.update(x[0], x[1]);
    const Eigen::Vector3d e = weight_ * (ctx_.tree->center_of_mass(poses) - target_);
    for (int i = 0; i < rows_; ++i) r[i] = e[i];
    if (jac != nullptr) {
      ctx_.chain->com(poses, Eigen::Vector3d(x[0][3], x[0][4], x[0][5]), jc_);
      scatter_rows(weight_ * jc_.topRows(rows_), 0, n_, jac);
    }
    return true;
  }

 private:
  const SolveContext& ctx_;
  mutable Kinematics kin_;
  int n_;
  Eigen::Vector3d target_;
  int rows_;
  double weight_;
  mutable Eigen::MatrixXd jc_;
};

/// Pelvis yaw: weight * (z of the base rotation vector - reference), about the yaw for the small
/// tilts of a standing posture. Nothing else keeps the base facing the heading: the hip yaws
/// cost the reference term little, and a foot reaching for a far placement twists the pelvis
/// (the stair: 28 degrees), which the controller must undo during the next weight shift.
class BaseYawCost : public ceres::CostFunction {
 public:
  BaseYawCost(double weight, double yaw) : weight_(weight), yaw_(yaw) {
    set_num_residuals(1);
    mutable_parameter_block_sizes()->push_back(kBaseSize);
  }
  bool Evaluate(double const* const* x, double* r, double** jac) const override {
    r[0] = weight_ * (x[0][5] - yaw_);
    if (jac != nullptr && jac[0] != nullptr) {
      std::fill(jac[0], jac[0] + kBaseSize, 0.0);
      jac[0][5] = weight_;
    }
    return true;
  }

 private:
  double weight_;
  double yaw_;
};

/// Linear residual scale * (x - offset), exact Jacobian (reference posture, weight regularization).
class LinearCost : public ceres::CostFunction {
 public:
  LinearCost(double scale, Eigen::VectorXd offset) : scale_(scale), offset_(std::move(offset)) {
    set_num_residuals(static_cast<int>(offset_.size()));
    mutable_parameter_block_sizes()->push_back(static_cast<int>(offset_.size()));
  }
  bool Evaluate(double const* const* x, double* r, double** jac) const override {
    const Eigen::Index n = offset_.size();
    Eigen::Map<Eigen::VectorXd>(r, n) =
        scale_ * (Eigen::Map<const Eigen::VectorXd>(x[0], n) - offset_);
    if (jac != nullptr && jac[0] != nullptr) {
      Eigen::Map<RowMajor>(jac[0], n, n) = scale_ * Eigen::MatrixXd::Identity(n, n);
    }
    return true;
  }

 private:
  double scale_;
  Eigen::VectorXd offset_;
};

/// Residuals of an analytic cost function without its Jacobian: the functor the numeric
/// fallback (PostureGeneratorConfig::analytic_jacobians = false) differentiates.
struct ResidualsOf {
  std::unique_ptr<ceres::CostFunction> cost;
  const std::vector<char>* rows = nullptr;
  bool operator()(double const* const* x, double* r) const { return cost->Evaluate(x, r, nullptr); }
};

/// A cost function with analytic Jacobians (ContactCost, EquilibriumCost), or for comparison the
/// same residuals differentiated numerically.
template <class Cost>
std::unique_ptr<ceres::CostFunction> analytic_or_numeric(const SolveContext& ctx, bool analytic,
                                                         bool central) {
  auto cost = std::make_unique<Cost>(ctx);
  if (analytic) {
    return cost;
  }
  const int m = cost->num_residuals();
  std::vector<int> sizes = cost->parameter_block_sizes();
  return std::make_unique<FiniteDiffCost<ResidualsOf>>(
      std::make_unique<ResidualsOf>(ResidualsOf{std::move(cost)}), m, std::move(sizes), kSmoothStep,
      central, false);
}

}  // namespace

std::unique_ptr<ceres::CostFunction> contact_cost(const SolveContext& ctx, bool analytic,
                                                  bool central) {
  return analytic_or_numeric<ContactCost>(ctx, analytic, central);
}

std::unique_ptr<ceres::CostFunction> equilibrium_cost(const SolveContext& ctx, bool analytic,
                                                      bool central) {
  return analytic_or_numeric<EquilibriumCost>(ctx, analytic, central);
}

std::unique_ptr<ceres::CostFunction> torque_cost(const SolveContext& ctx, bool central) {
  return std::make_unique<FiniteDiffCost<TorqueFunctor>>(
      std::make_unique<TorqueFunctor>(ctx), static_cast<int>(ctx.tree->num_actuated()),
      equilibrium_blocks(ctx), kSmoothStep, central, true);
}

std::unique_ptr<ceres::CostFunction> collision_cost(const SolveContext& ctx, bool central) {
  return std::make_unique<FiniteDiffCost<CollisionFunctor>>(
      std::make_unique<CollisionFunctor>(ctx), static_cast<int>(ctx.active_pairs.size()),
      std::vector<int>{kBaseSize, static_cast<int>(ctx.tree->num_actuated())}, kDistanceStep,
      central, true);
}

std::unique_ptr<ceres::CostFunction> com_pull_cost(const SolveContext& ctx,
                                                   const Eigen::Vector3d& target, double weight) {
  return std::make_unique<ComPullCost>(ctx, target, weight);
}

std::unique_ptr<ceres::CostFunction> base_yaw_cost(double weight, double yaw) {
  return std::make_unique<BaseYawCost>(weight, yaw);
}

std::unique_ptr<ceres::CostFunction> linear_cost(double scale, Eigen::VectorXd offset) {
  return std::make_unique<LinearCost>(scale, std::move(offset));
}

std::vector<ContactData> resolve_contacts(const robot::RobotModel& model, const robot::Scene& scene,
                                          const robot::KinematicTree& tree,
                                          const std::vector<Contact>& contacts,
                                          double support_margin) {
  if (contacts.empty()) {
    throw std::invalid_argument("PostureGenerator: a contact state needs at least one contact");
  }
  std::set<std::string> used;
  std::vector<ContactData> out;
  for (const Contact& c : contacts) {
    if (!used.insert(c.robot_surface).second) {
      throw std::invalid_argument("PostureGenerator: robot surface '" + c.robot_surface +
                                  "' appears twice in the contact state");
    }
    const robot::ContactSurface* rs = robot::find_surface(model.surfaces, c.robot_surface);
    if (rs == nullptr) {
      throw std::invalid_argument("PostureGenerator: unknown robot surface '" + c.robot_surface +
                                  "'");
    }
    const robot::ContactSurface* ss = robot::find_surface(scene.surfaces, c.scene_surface);
    if (ss == nullptr) {
      throw std::invalid_argument("PostureGenerator: unknown scene surface '" + c.scene_surface +
                                  "' in scene '" + scene.name + "'");
    }
    ContactData d;
    d.link = tree.link_index(rs->frame);
    d.surface_in_link = rs->pose;
    {
      // Capped at half of each half-size: a small palm keeps a support rectangle.
      robot::ContactSurface inner = *rs;
      inner.half_x -= std::min(support_margin, 0.5 * rs->half_x);
      inner.half_y -= std::min(support_margin, 0.5 * rs->half_y);
      d.corners_in_link = inner.corners_in_frame();
    }
    d.target = scene.goal_robot_surface_pose(c);
    const Eigen::Isometry3d scene_frame = scene.surface_in_world(c.scene_surface);
    d.edges = friction_pyramid(scene_frame, ss->friction);
    d.normal = scene_frame.linear().col(2);
    d.mu = ss->friction;
    out.push_back(d);
  }
  return out;
}

}  // namespace mindstep::planner::costs
