#pragma once
// The one assembler of the posture generator's least-squares problem: the parameter blocks with
// their bounds and the residual blocks (posture_costs.h) of one solver stage. The generator's
// weight-shift pre-stage and its main stages differ only in the terms selected here.

#include <ceres/ceres.h>

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "planner/posture_costs.h"

namespace mindstep::planner::costs {

/// The parameters Ceres moves, owned by the caller (they hold the solution after the solve).
struct PostureParameters {
  double* base = nullptr;                           ///< kBaseSize: position m, rotation vector rad
  Eigen::VectorXd* joints = nullptr;                ///< rad / m, actuated order
  std::vector<Eigen::VectorXd>* weights = nullptr;  ///< per contact, kWeightsPerContact each
};

/// A CoM pull term (com_pull_cost).
struct ComPull {
  Eigen::Vector3d target = Eigen::Vector3d::Zero();  ///< world, m; z NaN: horizontal only
  double weight = 0.0;                               ///< 1/m
};

/// Which terms one stage holds. Weights, reference terms and the choice of analytic or numeric
/// Jacobians come from the context's PostureGeneratorConfig.
struct PostureProblemTerms {
  const Eigen::VectorXd* lower = nullptr;  ///< joint bounds, rad / m
  const Eigen::VectorXd* upper = nullptr;
  const Eigen::VectorXd* reference = nullptr;  ///< reference posture (joints), rad / m
  double reference_yaw = 0.0;                  ///< rad, of the base yaw pull
  /// Per contact: false holds its weights constant (a kinematic-only contact); empty: all free.
  std::vector<bool> loaded;
  /// The context of the contact-placement residuals when it differs from the problem's (the
  /// weight shift softens them); it must outlive the problem.
  const SolveContext* contact_context = nullptr;
  bool collisions = false;  ///< the collision hinges, when the context has active pairs
  std::optional<ComPull> com_pull;
  /// The edge-weight regularization ahead of the other residuals instead of after them (the
  /// weight-shift stage): the residual order is the row order of the Jacobian, so it decides
  /// the rounding of the QR solve, and the stages have always had their own orders.
  bool regularization_first = false;
};

/// Adds to the empty `problem` the parameter blocks of `x` (base, joints bounded by
/// terms.lower / terms.upper, then each contact's weights) and the residual blocks in this order:
/// [regularization,] contact placement, equilibrium, torque hinges, [collision hinges,]
/// [CoM pull,] [base yaw (weight_base_yaw > 0),] [reference posture (weight_posture > 0),]
/// [regularization]. `ctx` and the parameters must outlive the problem. Throws
/// std::invalid_argument on missing bounds or reference, or sizes that disagree with `ctx`.
void build_posture_problem(const SolveContext& ctx, const PostureProblemTerms& terms,
                           const PostureParameters& x, ceres::Problem& problem);

}  // namespace mindstep::planner::costs
