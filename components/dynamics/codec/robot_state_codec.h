#pragma once
// Reading the RobotState / JointTorques topics into the dynamics layer's types. The controller
// reads states and the plant reads torques with the same checks, so a controller cannot tell the
// Simbody plant from a robot driver speaking these topics. (The plant's publisher side, which
// knows the simulation's contact state, is plant/node/plant_state_codec.h.)

#include <Eigen/Core>
#include <string>

#include "dynamics/floating_base_state.h"
#include "mindstep/msg/JointTorques.h"
#include "mindstep/msg/RobotState.h"

namespace mindstep::dynamics {

/// Reads a state; returns false (with `error` naming the field) when sizes do not match the
/// model (`joints`) or a value is not finite.
bool from_message(const msg::RobotState& in, std::size_t joints, FloatingBaseState& out,
                  std::string& error);

/// Reads torques; false when the size is wrong or a value is not finite.
bool torques_from_message(const msg::JointTorques& in, Eigen::VectorXd& tau, std::string& error);

}  // namespace mindstep::dynamics
