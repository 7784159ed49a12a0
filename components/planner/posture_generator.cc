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

#include "planner/chain_jacobian.h"
#include "planner/friction_cone.h"

namespace mindstep::planner {

namespace {

constexpr int kBaseSize = 6;       // position (m) + rotation vector (rad), world frame
constexpr int kEdgesPerCorner = 4;
constexpr int kWeightsPerContact = 4 * kEdgesPerCorner;
constexpr double kSmoothStep = 1e-6;    // finite-difference step for kinematics and statics
constexpr double kDistanceStep = 1e-4;  // for FCL distances (GJK/EPA accurate to ~1e-7 m)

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

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d s;
  s << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return s;
}

/// Rotation vector of a rotation matrix (log map), accurate near identity.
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

/// Everything about one contact the residuals need, resolved once per solve().
struct ContactData {
  std::size_t link = 0;
  Eigen::Isometry3d surface_in_link = Eigen::Isometry3d::Identity();
  /// Where the corner forces act, link frame: the surface corners moved support_margin inward.
  std::array<Eigen::Vector3d, 4> corners_in_link;
  Eigen::Isometry3d target = Eigen::Isometry3d::Identity();  // robot surface pose wanted, world
  std::array<Eigen::Vector3d, 4> edges;                      // friction pyramid, world, unit
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();         // scene normal, world
  double mu = 0.0;
};

/// Constant data of one solve shared by the cost functions.
struct SolveContext {
  const robot::KinematicTree* tree = nullptr;
  const StaticTorques* torques = nullptr;
  const CollisionChecker* collisions = nullptr;
  const PostureGeneratorConfig* config = nullptr;
  const ChainJacobian* chain = nullptr;
  std::vector<ContactData> contacts;
  std::vector<std::size_t> active_pairs;
  Eigen::VectorXd effort;  // N·m per actuated joint
  double weight = 0.0;  // m g, N
  Eigen::Vector3d gravity{0.0, 0.0, -9.81};
};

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

using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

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

/// Corner force of edge-weight parameters s (force = m g * sum s_e² * edge_e).
Eigen::Vector3d corner_force(const ContactData& c, const double* s, double weight) {
  Eigen::Vector3d f = Eigen::Vector3d::Zero();
  for (int e = 0; e < kEdgesPerCorner; ++e) {
    f += s[e] * s[e] * c.edges[static_cast<std::size_t>(e)];
  }
  return weight * f;
}

/// Contact placement: per contact 3 position + 3 orientation residuals in the target frame, with
/// the analytic Jacobian: d(position) = Rt^T Jp, d(log(Rt^T R)) = Jl^-1(e) Rt^T Jw.
class ContactCost : public ceres::CostFunction {
 public:
  explicit ContactCost(const SolveContext& c)
      : ctx_(c), kin_(c), n_(static_cast<int>(c.tree->num_actuated())),
        jp_(3, c.chain->num_params()), jw_(3, c.chain->num_params()),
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
      : ctx_(c), kin_(c), n_(static_cast<int>(c.tree->num_actuated())),
        jc_(3, c.chain->num_params()), jp_(3, c.chain->num_params()),
        jm_(3, c.chain->num_params()) {
    set_num_residuals(6);
    std::vector<int> sizes{kBaseSize, n_};
    sizes.resize(2 + c.contacts.size(), kWeightsPerContact);
    *mutable_parameter_block_sizes() = std::move(sizes);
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
/// EquilibriumCost. Numeric Jacobian (see HingeFiniteDiffCost).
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
      : ctx_(c), kin_(c), n_(static_cast<int>(c.tree->num_actuated())), target_(target),
        rows_(std::isfinite(target.z()) ? 3 : 2), weight_(weight),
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

/// Finite differences with an absolute step per parameter (m, rad or unit weight). Ceres'
/// relative steps shrink to 1.5e-8 at parameters equal to 0 (most joints at half-sitting), far
/// below the accuracy of the GJK/EPA distances. With `hinges`, the residuals are hinges
/// max(0, .): rows at 0 get a zero Jacobian row without differencing (the one-sided derivative
/// of an inactive hinge), and when every row is 0 no functor call is made at all: the torque
/// and collision hinges are inactive at most evaluations.
template <typename Functor>
class FiniteDiffCost : public ceres::CostFunction {
 public:
  FiniteDiffCost(std::unique_ptr<Functor> functor, int num_residuals, std::vector<int> blocks,
                 double step, bool central, bool hinges)
      : functor_(std::move(functor)), step_(step), central_(central), hinges_(hinges),
        plus_(static_cast<std::size_t>(num_residuals)), minus_(plus_.size()),
        active_(plus_.size(), 1) {
    set_num_residuals(num_residuals);
    *mutable_parameter_block_sizes() = std::move(blocks);
    int largest = 0;
    for (int b : parameter_block_sizes()) {
      largest = std::max(largest, b);
    }
    scratch_.resize(static_cast<std::size_t>(largest));
  }
  bool Evaluate(double const* const* x, double* r, double** jac) const override {
    if (!(*functor_)(x, r)) {
      return false;
    }
    if (jac == nullptr) {
      return true;
    }
    const auto& sizes = parameter_block_sizes();
    const int m = num_residuals();
    bool any = !hinges_;
    if (hinges_) {
      for (int i = 0; i < m; ++i) {
        active_[static_cast<std::size_t>(i)] = r[i] != 0.0 ? 1 : 0;
        any |= r[i] != 0.0;
      }
    }
    if (!any) {
      for (std::size_t b = 0; b < sizes.size(); ++b) {
        if (jac[b] != nullptr) {
          std::fill(jac[b], jac[b] + m * sizes[b], 0.0);
        }
      }
      return true;
    }
    if (hinges_) {
      functor_->rows = &active_;
    }
    std::vector<const double*>& params = params_;
    params.assign(x, x + sizes.size());
    bool ok = true;
    for (std::size_t b = 0; b < sizes.size() && ok; ++b) {
      if (jac[b] == nullptr) {
        continue;
      }
      std::copy(x[b], x[b] + sizes[b], scratch_.begin());
      params[b] = scratch_.data();
      for (int c = 0; c < sizes[b] && ok; ++c) {
        const double x0 = scratch_[static_cast<std::size_t>(c)];
        scratch_[static_cast<std::size_t>(c)] = x0 + step_;
        ok = (*functor_)(params.data(), plus_.data());
        if (ok && central_) {
          scratch_[static_cast<std::size_t>(c)] = x0 - step_;
          ok = (*functor_)(params.data(), minus_.data());
        }
        scratch_[static_cast<std::size_t>(c)] = x0;
        // Forward differences reuse the residuals at x: half the evaluations, O(step) error.
        const double* lower = central_ ? minus_.data() : r;
        const double span = central_ ? 2.0 * step_ : step_;
        for (int i = 0; i < m; ++i) {
          jac[b][i * sizes[b] + c] = active_[static_cast<std::size_t>(i)] != 0
                                         ? (plus_[static_cast<std::size_t>(i)] - lower[i]) / span
                                         : 0.0;
        }
      }
      params[b] = x[b];
    }
    functor_->rows = nullptr;
    return ok;
  }

 private:
  std::unique_ptr<Functor> functor_;
  double step_;
  bool central_;
  bool hinges_;
  mutable std::vector<double> plus_, minus_, scratch_;
  mutable std::vector<char> active_;
  mutable std::vector<const double*> params_;
};

/// A cost function with analytic Jacobians (ContactCost, EquilibriumCost), or for comparison the
/// same residuals differentiated numerically.
template <class Cost>
ceres::CostFunction* analytic_or_numeric(const SolveContext& ctx, bool analytic, bool central) {
  auto cost = std::make_unique<Cost>(ctx);
  if (analytic) {
    return cost.release();
  }
  const int m = cost->num_residuals();
  std::vector<int> sizes = cost->parameter_block_sizes();
  return new FiniteDiffCost<ResidualsOf>(std::make_unique<ResidualsOf>(ResidualsOf{std::move(cost)}),
                                         m, std::move(sizes), kSmoothStep, central, false);
}

ceres::CostFunction* contact_cost(const SolveContext& ctx, bool analytic, bool central) {
  return analytic_or_numeric<ContactCost>(ctx, analytic, central);
}

ceres::CostFunction* equilibrium_cost(const SolveContext& ctx, bool analytic, bool central) {
  return analytic_or_numeric<EquilibriumCost>(ctx, analytic, central);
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
    : model_(model), scene_(scene), config_(config), tree_(model), torques_(model, tree_),
      collisions_(model, scene, tree_), chain_(model, tree_) {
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
      throw std::invalid_argument("PostureGenerator: joint '" + info.name +
                                  "' has effort limit " + std::to_string(info.effort) +
                                  ", expected > 0");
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
    touching.insert({model_.surface(c.robot_surface).frame,
                     scene_.surface(c.scene_surface).frame});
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

namespace {

std::vector<ContactData> resolve_contacts(const robot::RobotModel& model,
                                          const robot::Scene& scene,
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

}  // namespace

PostureResult PostureGenerator::solve(const std::vector<Contact>& contacts) const {
  return solve(contacts, reference());
}

PostureResult PostureGenerator::solve(const std::vector<Contact>& contacts,
                                      const Posture& initial) const {
  return solve(contacts, initial, std::vector<bool>(contacts.size(), true));
}

PostureResult PostureGenerator::solve(const std::vector<Contact>& contacts,
                                      const Posture& initial, const std::vector<bool>& loaded,
                                      bool shift_weight_first,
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
  SolveContext ctx;
  ctx.tree = &tree_;
  ctx.torques = &torques_;
  ctx.collisions = &collisions_;
  ctx.config = &config_;
  ctx.chain = &chain_;
  ctx.contacts = resolve_contacts(model_, scene_, tree_, contacts, config_.support_margin);
  ctx.active_pairs = active_pairs(contacts);
  ctx.effort = effort_;
  ctx.weight = tree_.total_mass() * 9.81;
  const std::size_t k = ctx.contacts.size();

  std::array<double, kBaseSize> base{};
  Eigen::Map<Eigen::Vector3d>(base.data()) = initial.base.translation();
  Eigen::Map<Eigen::Vector3d>(base.data() + 3) = rotation_vector(initial.base.linear());
  Eigen::VectorXd q = initial.joints.cwiseMax(lower_).cwiseMin(upper_);
  const Eigen::Vector3d scene_x = scene_.base_pose.linear().col(0);
  const double reference_yaw = std::atan2(scene_x.y(), scene_x.x());
  // Edge weights are squares of the parameters: nonnegative by construction. (Ceres' projection
  // of LM steps onto bounds stalls when most of the 16 weights per contact sit at zero.) Start
  // with the weight shared evenly over all edges.
  const auto num_loaded =
      static_cast<double>(std::count(loaded.begin(), loaded.end(), true));
  std::vector<Eigen::VectorXd> w(
      k, Eigen::VectorXd::Constant(kWeightsPerContact,
                                   std::sqrt(1.0 / (kWeightsPerContact * num_loaded))));
  for (std::size_t i = 0; i < k; ++i) {
    if (!loaded[i]) {
      w[i].setZero();  // held constant below: an unloaded contact exerts no force
    }
  }

  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_QR;
  options.max_num_iterations = config_.max_iterations;
  options.function_tolerance = config_.function_tolerance;
  options.gradient_tolerance = 1e-12;
  options.parameter_tolerance = 1e-12;
  options.logging_type = ceres::SILENT;
  options.num_threads = 1;

  PostureResult result;
  // The result at the current parameters (also the early-exit test of stop_when_feasible).
  auto assemble = [&] {
    result.forces.clear();
    result.posture.base = base_from_params(base.data());
    result.posture.joints = q;
    const double weight = ctx.weight;
    for (std::size_t i = 0; i < k; ++i) {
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
    result.torques.resize(n);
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
                      r.friction_violation <= config_.tolerance_force &&
                      r.joint_limit <= 1e-9 && r.torque_limit <= config_.tolerance_torque &&
                      r.min_distance >= -config_.tolerance_penetration;
  };
  // The CoM over the area-weighted centroid of the loaded contacts' placements (a remove state:
  // over the sole that stays; a palm on a rail next to a sole counts for its small area, so the
  // CoM is not pulled sideways onto the hand).
  const bool shifting = shift_weight_first && num_loaded < static_cast<double>(k);
  Eigen::Vector3d target(0.0, 0.0, std::numeric_limits<double>::quiet_NaN());
  double area = 0.0;
  for (std::size_t i = 0; shifting && i < k; ++i) {
    if (loaded[i]) {
      const robot::ContactSurface& rs = model_.surface(contacts[i].robot_surface);
      const double a = rs.half_x * rs.half_y;
      target.head<2>() += a * ctx.contacts[i].target.translation().head<2>();
      area += a;
    }
  }
  if (area > 0.0) target.head<2>() /= area;
  if (com_target) target = *com_target;
  const bool holding = shifting || com_target.has_value();
  if (shifting) {
    // The weight shift of a remove state, as the controller performs it: every contact still
    // loaded, the CoM pulled over the centroid of the contacts that stay loaded. Solved directly,
    // the unloaded contact's zero force makes the equilibrium residual large all the way from
    // the parent's posture (the stair: 0.45 m of CoM travel, the rear foot on the floor), and LM
    // settles in a local minimum that trades the contacts against it (feet 4-7 cm off, 5-15 N·m
    // unbalanced); with every contact loaded, the equilibrium holds along the whole shift. A
    // weaker pull (weight_com_hold) stays on in the stages below: among balanced postures it
    // prefers the CoM well inside the support, traded against the reference posture (at the
    // full pull the stair's posture crouches to a 2 rad knee to put the CoM on the sole centre).
    std::vector<Eigen::VectorXd> w_all(
        k, Eigen::VectorXd::Constant(kWeightsPerContact,
                                     std::sqrt(1.0 / (kWeightsPerContact * static_cast<double>(k)))));
    ceres::Problem problem;
    problem.AddParameterBlock(base.data(), kBaseSize);
    problem.AddParameterBlock(q.data(), n);
    for (int j = 0; j < n; ++j) {
      problem.SetParameterLowerBound(q.data(), j, lower_[j]);
      problem.SetParameterUpperBound(q.data(), j, upper_[j]);
    }
    std::vector<int> sizes{kBaseSize, n};
    std::vector<double*> blocks{base.data(), q.data()};
    for (Eigen::VectorXd& wc : w_all) {
      problem.AddParameterBlock(wc.data(), kWeightsPerContact);
      sizes.push_back(kWeightsPerContact);
      blocks.push_back(wc.data());
      problem.AddResidualBlock(new LinearCost(config_.weight_force_regularization,
                                              Eigen::VectorXd::Zero(kWeightsPerContact)),
                               nullptr, wc.data());
    }
    // Contacts softened for the shift: with stiff contact penalties the pull crawls along a
    // narrow valley (the stair from double support: 200 LM iterations for half the way); the
    // stages below restore them from a posture that is already balanced.
    PostureGeneratorConfig soft = config_;
    soft.weight_position *= config_.shift_contact_scale;
    soft.weight_orientation *= config_.shift_contact_scale;
    SolveContext soft_ctx = ctx;
    soft_ctx.config = &soft;
    problem.AddResidualBlock(
        contact_cost(soft_ctx, config_.analytic_jacobians, config_.central_differences), nullptr,
        {base.data(), q.data()});
    problem.AddResidualBlock(
        equilibrium_cost(ctx, config_.analytic_jacobians, config_.central_differences), nullptr,
        blocks);
    problem.AddResidualBlock(
        new FiniteDiffCost<TorqueFunctor>(std::make_unique<TorqueFunctor>(ctx), n,
                                          std::move(sizes), kSmoothStep,
                                          config_.central_differences, true),
        nullptr, blocks);
    problem.AddResidualBlock(new ComPullCost(ctx, target, config_.weight_com_shift), nullptr,
                             {base.data(), q.data()});
    if (config_.weight_base_yaw > 0.0) {
      problem.AddResidualBlock(new BaseYawCost(config_.weight_base_yaw, reference_yaw), nullptr,
                               base.data());
    }
    if (config_.weight_posture > 0.0) {
      problem.AddResidualBlock(new LinearCost(config_.weight_posture, reference_), nullptr,
                               q.data());
    }
    ceres::Solver::Summary summary;
    ceres::Solve(options, &problem, &summary);
    result.iterations += static_cast<int>(summary.iterations.size());
    result.solver_report += "weight shift: " + summary.BriefReport() + "; ";
  }

  bool assembled = false;
  // Stage 1 reaches the contacts and equilibrium; stage 2 adds the collision hinges, whose
  // signed-distance gradients are only informative near a sensible posture.
  for (int stage = 0; stage < 3; ++stage) {
    ceres::Problem problem;
    problem.AddParameterBlock(base.data(), kBaseSize);
    problem.AddParameterBlock(q.data(), n);
    for (int j = 0; j < n; ++j) {
      problem.SetParameterLowerBound(q.data(), j, lower_[j]);
      problem.SetParameterUpperBound(q.data(), j, upper_[j]);
    }
    for (std::size_t i = 0; i < k; ++i) {
      problem.AddParameterBlock(w[i].data(), kWeightsPerContact);
      if (!loaded[i]) {
        problem.SetParameterBlockConstant(w[i].data());
      }
    }
    problem.AddResidualBlock(
        contact_cost(ctx, config_.analytic_jacobians, config_.central_differences), nullptr,
        {base.data(), q.data()});
    {
      std::vector<int> sizes{kBaseSize, n};
      std::vector<double*> blocks{base.data(), q.data()};
      for (Eigen::VectorXd& wc : w) {
        sizes.push_back(kWeightsPerContact);
        blocks.push_back(wc.data());
      }
      problem.AddResidualBlock(
          equilibrium_cost(ctx, config_.analytic_jacobians, config_.central_differences),
          nullptr, blocks);
      problem.AddResidualBlock(
          new FiniteDiffCost<TorqueFunctor>(std::make_unique<TorqueFunctor>(ctx), n,
                                            std::move(sizes), kSmoothStep,
                                            config_.central_differences, true),
          nullptr, blocks);
    }
    if (stage >= 1 && !ctx.active_pairs.empty()) {
      problem.AddResidualBlock(
          new FiniteDiffCost<CollisionFunctor>(std::make_unique<CollisionFunctor>(ctx),
                                               static_cast<int>(ctx.active_pairs.size()),
                                               {kBaseSize, n}, kDistanceStep,
                                               config_.central_differences, true),
          nullptr, {base.data(), q.data()});
    }
    if (holding && config_.weight_com_hold > 0.0) {
      problem.AddResidualBlock(new ComPullCost(ctx, target, config_.weight_com_hold), nullptr,
                               {base.data(), q.data()});
    }
    if (config_.weight_base_yaw > 0.0) {
      problem.AddResidualBlock(new BaseYawCost(config_.weight_base_yaw, reference_yaw), nullptr,
                               base.data());
    }
    if (config_.weight_posture > 0.0) {
      problem.AddResidualBlock(new LinearCost(config_.weight_posture, reference_), nullptr,
                               q.data());
    }
    for (Eigen::VectorXd& wc : w) {
      problem.AddResidualBlock(new LinearCost(config_.weight_force_regularization,
                                              Eigen::VectorXd::Zero(kWeightsPerContact)),
                               nullptr, wc.data());
    }
    ceres::Solver::Summary summary;
    ceres::Solve(options, &problem, &summary);
    result.iterations += static_cast<int>(summary.iterations.size());
    result.solver_report += (stage == 0 ? "stage 1: " : "; stage " + std::to_string(stage + 1) + ": ") + summary.BriefReport();
    if (config_.stop_when_feasible) {
      // Done once feasible with no collision hinge active: the later stages would only trade
      // the reference-posture term against hinges that are all zero.
      assemble();
      assembled = true;
      if (result.feasible && (stage >= 1 || result.residuals.min_distance >= config_.collision_margin)) {
        break;
      }
      assembled = stage == 2;
    }
  }

  if (!assembled) {
    assemble();
  }
  result.solve_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

void PostureGenerator::smooth_residuals(const std::vector<Contact>& contacts,
                                        const Eigen::VectorXd& x, Eigen::VectorXd& residuals,
                                        Eigen::MatrixXd* jacobian) const {
  SolveContext ctx;
  ctx.tree = &tree_;
  ctx.torques = &torques_;
  ctx.collisions = &collisions_;
  ctx.config = &config_;
  ctx.chain = &chain_;
  ctx.contacts = resolve_contacts(model_, scene_, tree_, contacts, config_.support_margin);
  ctx.effort = effort_;
  ctx.weight = tree_.total_mass() * 9.81;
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
      std::unique_ptr<ceres::CostFunction>(
          contact_cost(ctx, config_.analytic_jacobians, config_.central_differences)),
      std::unique_ptr<ceres::CostFunction>(
          equilibrium_cost(ctx, config_.analytic_jacobians, config_.central_differences))};
  int row = 0;
  for (const auto& cost : costs) {
    const int m = cost->num_residuals();
    const auto& sizes = cost->parameter_block_sizes();
    std::vector<RowMajor> jac_blocks;
    std::vector<double*> jac_ptrs;
    for (int size : sizes) {
      jac_blocks.emplace_back(m, size);
    }
    for (RowMajor& b : jac_blocks) {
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
      resolve_contacts(model_, scene_, tree_, contacts, config_.support_margin);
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
    r.contact_position = std::max(r.contact_position,
                                  (actual.translation() - c.target.translation()).norm());
    r.contact_orientation = std::max(
        r.contact_orientation,
        rotation_vector(c.target.linear().transpose() * actual.linear()).norm());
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
    r.joint_limit = std::max({r.joint_limit, lower_[j] - posture.joints[j],
                              posture.joints[j] - upper_[j]});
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
