#pragma once
// The moving-link task of the whole-body QP (formulation in whole_body_qp.h): the 6-D
// acceleration of the FSM's moving surface frame (origin at the surface centre, world axes)
// toward a PD on its position (with the target's feed-forward velocity) and orientation target,
//   J nudot + J̇ nu = [k_p,p e_p + k_d,p (v* − v); k_p,o e_o − k_d,o ω],
// weighted by w: rows A = J on nudot, target b = the right-hand side minus J̇ nu.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "controller/surface_frame.h"
#include "controller/whole_body_qp_problem.h"

namespace mindstep::controller {

/// Gains and weight of the moving-link task (k_p in 1/s², k_d in 1/s).
struct MovingLinkGains {
  double weight = 1000.0;
  double position_kp = 100.0;
  double position_kd = 20.0;
  double orientation_kp = 100.0;
  double orientation_kd = 20.0;
};

class MovingLinkTask {
 public:
  /// `surfaces`: the robot's surface frames. Sized for nv velocities (allocates; call once).
  MovingLinkTask(std::vector<SurfaceFrame> surfaces, const MovingLinkGains& gains, int nv);

  /// Errors of the moving surface at the measured state.
  struct Errors {
    double position = 0.0;     ///< m, |target − origin|
    double orientation = 0.0;  ///< rad
  };

  /// Adds w JᵀJ and −w Jᵀb to the nudot block of qp.H and qp.g for robot surface `surface`
  /// (index checked by the caller) toward `position` (m), `target_velocity` (m/s) and `orientation`
  /// (world; normalised here). 1 kHz path: allocates only inside the model's queries.
  Errors add(const QpLayout& layout, const RobotDynamics& dynamics, int surface,
             const Eigen::Vector3d& position, const Eigen::Vector3d& target_velocity,
             const Eigen::Quaterniond& orientation, QpStorage& qp);

  /// The rows A = J (6 x nv) and target b (m/s², rad/s²) of the last add().
  const Eigen::MatrixXd& rows() const { return J_; }
  const Eigen::VectorXd& target() const { return b_; }

 private:
  std::vector<SurfaceFrame> surfaces_;
  MovingLinkGains gains_;
  Eigen::MatrixXd J_;  // 6 x nv
  Eigen::VectorXd b_;  // 6
};

}  // namespace mindstep::controller
