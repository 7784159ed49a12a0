#pragma once
// The residual blocks of the posture generator's least-squares problem (posture_generator.h), as
// Ceres cost functions over the parameter blocks x = (base: position m + rotation vector rad,
// world frame; joints rad / m, actuated order; per contact 16 edge-weight parameters s, the
// corner force being m g sum_e s_e² edge_e). Contact placement, static equilibrium, the CoM
// pull, the base yaw and the linear terms have analytic Jacobians; the torque-limit and
// collision hinges are differenced numerically (finite_diff_cost.h), only while active.
// Internal to the planner library and its tests: Ceres types appear in the interface.

#include <ceres/ceres.h>

#include <Eigen/Geometry>
#include <array>
#include <memory>
#include <vector>

#include "planner/chain_jacobian.h"
#include "planner/collision_checker.h"
#include "planner/posture_generator.h"
#include "planner/static_torques.h"
#include "robot/kinematics.h"

namespace mindstep::planner::costs {

constexpr int kBaseSize = 6;  ///< base parameters: position (m) + rotation vector (rad), world
constexpr int kEdgesPerCorner = 4;
constexpr int kWeightsPerContact = 4 * kEdgesPerCorner;
constexpr double kSmoothStep = 1e-6;    ///< finite-difference step for kinematics and statics
constexpr double kDistanceStep = 1e-4;  ///< for FCL distances (GJK/EPA accurate to ~1e-7 m)

using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

/// Base pose of the 6 base parameters.
Eigen::Isometry3d base_from_params(const double* x);
/// Rotation vector of a rotation matrix (log map), accurate near identity.
Eigen::Vector3d rotation_vector(const Eigen::Matrix3d& r);

/// Everything about one contact the residuals need, resolved once per solve.
struct ContactData {
  std::size_t link = 0;
  Eigen::Isometry3d surface_in_link = Eigen::Isometry3d::Identity();
  /// Where the corner forces act, link frame: the surface corners moved support_margin inward.
  std::array<Eigen::Vector3d, 4> corners_in_link;
  Eigen::Isometry3d target = Eigen::Isometry3d::Identity();  ///< robot surface pose wanted, world
  std::array<Eigen::Vector3d, 4> edges;                      ///< friction pyramid, world, unit
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();         ///< scene normal, world
  double mu = 0.0;
};

/// Resolves `contacts` against the robot and scene. Throws std::invalid_argument on no contact,
/// a repeated robot surface or an unknown robot or scene surface.
std::vector<ContactData> resolve_contacts(const robot::RobotModel& model, const robot::Scene& scene,
                                          const robot::KinematicTree& tree,
                                          const std::vector<Contact>& contacts,
                                          double support_margin);

/// Constant data of one solve shared by the cost functions; must outlive them.
struct SolveContext {
  const robot::KinematicTree* tree = nullptr;
  const StaticTorques* torques = nullptr;
  const CollisionChecker* collisions = nullptr;
  const PostureGeneratorConfig* config = nullptr;
  const ChainJacobian* chain = nullptr;
  std::vector<ContactData> contacts;
  std::vector<std::size_t> active_pairs;  ///< CollisionChecker pair indices
  Eigen::VectorXd effort;                 ///< N·m per actuated joint
  double weight = 0.0;                    ///< m g, N
  Eigen::Vector3d gravity{0.0, 0.0, -9.81};
};

/// Corner force (world, N) of the 4 edge-weight parameters `s` of one corner.
Eigen::Vector3d corner_force(const ContactData& c, const double* s, double weight);

/// Contact placement: per contact 3 position + 3 orientation residuals in the target frame,
/// weighted by weight_position (1/m) and weight_orientation (1/rad). Blocks: base, joints.
/// Analytic Jacobian unless `analytic` is false (then differenced, central or forward).
std::unique_ptr<ceres::CostFunction> contact_cost(const SolveContext& ctx, bool analytic,
                                                  bool central);

/// Static equilibrium: 6 residuals, the wrench of gravity and the corner forces about the CoM,
/// per unit of m g (moments per m g · 1 m) times weight_equilibrium. Blocks: base, joints, then
/// the edge-weight parameters of each contact. Jacobian as contact_cost.
std::unique_ptr<ceres::CostFunction> equilibrium_cost(const SolveContext& ctx, bool analytic,
                                                      bool central);

/// Torque-limit hinges: per actuated joint weight_torque * max(0, |tau| - effort) / effort, tau
/// the static torques of the corner forces. Blocks as equilibrium_cost. Numeric Jacobian.
std::unique_ptr<ceres::CostFunction> torque_cost(const SolveContext& ctx, bool central);

/// Collision hinges: weight_collision * max(0, margin - d) per active pair, d the signed
/// distance (m). Blocks: base, joints. Numeric Jacobian (step kDistanceStep).
std::unique_ptr<ceres::CostFunction> collision_cost(const SolveContext& ctx, bool central);

/// CoM pull: weight (1/m) * (CoM - target), horizontal only when target.z() is NaN (2 residuals,
/// else 3). Blocks: base, joints. Analytic Jacobian.
std::unique_ptr<ceres::CostFunction> com_pull_cost(const SolveContext& ctx,
                                                   const Eigen::Vector3d& target, double weight);

/// Pelvis yaw: weight (1/rad) * (z of the base rotation vector - yaw), about the yaw for the
/// small tilts of a standing posture. Block: base. Exact Jacobian.
std::unique_ptr<ceres::CostFunction> base_yaw_cost(double weight, double yaw);

/// scale * (x - offset) over one block of offset's size (reference posture, edge-weight
/// regularization). Exact Jacobian.
std::unique_ptr<ceres::CostFunction> linear_cost(double scale, Eigen::VectorXd offset);

}  // namespace mindstep::planner::costs
