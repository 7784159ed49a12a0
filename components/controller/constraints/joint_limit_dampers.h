#pragma once
// Joint position limits in the whole-body QP as velocity dampers (Faverjon–Tournassoud, with d
// the distance to the limit): within the influence distance d_i,
//   q̇ + Δt q̈ ≥ −ξ (d − d_s) / (d_i − d_s)   (mirrored at the upper limit),
// which are simple bounds on the joint accelerations, clipped to ± a_max so that a joint entering
// the zone fast asks for a finite deceleration. The base accelerations are left free.

#include <Eigen/Core>

#include "controller/whole_body_qp_problem.h"
#include "dynamics/floating_base_state.h"

namespace mindstep::controller {

/// Damper constants (validated by WholeBodyQpConfig::validate).
struct JointLimitDamperParameters {
  double time_step = 1e-3;          ///< Δt, s
  double influence_distance = 0.1;  ///< d_i, rad or m
  double safety_distance = 0.01;    ///< d_s, rad or m, 0 ≤ d_s < d_i
  double gain = 0.5;                ///< ξ, rad/s or m/s
  double max_acceleration = 500.0;  ///< a_max, rad/s² or m/s²
};

class JointLimitDampers {
 public:
  /// `lower`, `upper`: joint position limits, actuated order (±inf for a continuous joint).
  JointLimitDampers(Eigen::VectorXd lower, Eigen::VectorXd upper,
                    const JointLimitDamperParameters& params);

  /// Entries 0..nv−1 of qp.x_lower / qp.x_upper (base: ±inf; joints: the dampers' bounds, +-inf
  /// outside the influence zone). No allocation.
  void assemble_bounds(const QpLayout& layout, const dynamics::FloatingBaseState& state,
                       QpStorage& qp) const;

 private:
  Eigen::VectorXd lower_, upper_;
  JointLimitDamperParameters params_;
};

}  // namespace mindstep::controller
