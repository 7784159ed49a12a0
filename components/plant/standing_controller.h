#pragma once
// A posture-holding controller: PD about a posture plus a feed-forward that balances gravity with
// contact wrenches on the given surfaces (least-norm distribution of the base's gravity wrench).
// It is the plant's reference torque source: the standing tests use it, and so does the
// mindstep-hold process, the test torque publisher that exercises the plant over DDS.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "dynamics/simbody_robot.h"
#include "plant/plant_simulation.h"

namespace mindstep::plant {

class StandingController {
 public:
  /// robot: the model whose state the torques are computed at (the plant's own robot(), or a
  /// copy kept in sync with set_state()). Gains are capped so the explicit PD stays stable at
  /// time_step for each joint's lightest effective inertia.
  StandingController(const dynamics::SimbodyRobot& robot, const Eigen::VectorXd& posture,
                     const std::vector<std::string>& surfaces, double kp_max = 2000.0,
                     double time_step = 1e-3);
  /// Torques (N·m, actuated order) for the robot's current state. Called at 1 kHz.
  const Eigen::VectorXd& torque(const PlantState& state) { return torque(state.robot); }
  const Eigen::VectorXd& torque(const dynamics::FloatingBaseState& state);

 private:
  const dynamics::SimbodyRobot& robot_;
  Eigen::VectorXd posture_, kp_, kd_, tau_, g_;
  std::vector<int> links_;
  std::vector<Eigen::Vector3d> points_;
  Eigen::MatrixXd J_, Jc_;
};

}  // namespace mindstep::plant
