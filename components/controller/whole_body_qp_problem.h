#pragma once
// The QP one tick of WholeBodyQp assembles (formulation in whole_body_qp.h), as the task objects
// (tasks/) and constraint assemblers (constraints/) see it: its shape, the measured state's
// dynamics they all read, and the dense storage they write into.
//
// x = [nudot (nv = 6 + n, wire order of dynamics::FloatingBaseState), w (16 per active contact)].
// Every matrix is sized once for the most contacts and inequality rows; a tick uses the top-left
// part its layout gives, so assembling never allocates.

#include <Eigen/Core>

#include "dynamics/floating_base_state.h"
#include "dynamics/simbody_robot.h"

namespace mindstep::controller {

/// Generator weights per contact: 4 corners x 4 edges of the friction pyramid.
inline constexpr int kContactGenerators = 16;

/// Shape of one tick's QP.
struct QpLayout {
  int n = 0;   ///< actuated joints
  int nv = 0;  ///< generalized velocities, 6 + n
  int nc = 0;  ///< active contacts
  /// Generator weights, 16 nc.
  int nw() const { return kContactGenerators * nc; }
  /// Decision variables, nv + nw.
  int nx() const { return nv + nw(); }
  /// Equality rows: 6 base rows of the equations of motion, 6 non-sliding rows per contact.
  int num_equalities() const { return 6 + 6 * nc; }
};

/// The measured state's dynamics every term reads; refreshed once per tick by update().
struct RobotDynamics {
  /// Sized for a model of nv generalized velocities (allocates; call once).
  explicit RobotDynamics(int nv);

  /// Reads the mass matrix, bias forces and velocity of `model` (already set to `state`; both
  /// must outlive this tick's use). 1 kHz path: allocates only inside the model's own queries.
  void update(const dynamics::SimbodyRobot& model, const dynamics::FloatingBaseState& state);

  const dynamics::SimbodyRobot* model = nullptr;
  const dynamics::FloatingBaseState* state = nullptr;
  Eigen::MatrixXd M;   ///< mass matrix, nv x nv, kg or kg·m², wire order
  Eigen::VectorXd h;   ///< bias forces (Coriolis, centrifugal, gravity), N or N·m
  Eigen::VectorXd nu;  ///< generalized velocity, m/s or rad/s
};

/// Dense storage of the QP: ½ xᵀ H x + gᵀ x subject to A_eq x = b_eq,
/// c_lower ≤ C x ≤ c_upper, x_lower ≤ x ≤ x_upper.
struct QpStorage {
  /// Zero storage for up to the given sizes (allocates; call once).
  QpStorage(int max_variables, int max_equalities, int max_inequalities);

  /// Zeroes the objective and the equality matrix of `layout` (what every term adds onto; the
  /// other parts are overwritten by their assemblers). No allocation.
  void reset(const QpLayout& layout);

  Eigen::MatrixXd H, A_eq, C;
  Eigen::VectorXd g, b_eq, c_lower, c_upper, x_lower, x_upper;
};

}  // namespace mindstep::controller
