#pragma once
// Mapping between the plant core's state and the RobotState / JointTorques topics. The same
// mapping serves the plant (which publishes states) and controllers (which read them), so a
// controller cannot tell the Simbody plant from a robot driver speaking these topics.

#include <string>

#include "mindstep/msg/JointTorques.h"
#include "mindstep/msg/RobotState.h"
#include "plant/plant_simulation.h"

namespace mindstep::plant {

/// Fills `out` (no allocation once its sequences have grown to size).
void to_message(const PlantState& state, const std::string& robot_id, msg::RobotState& out);

/// Reads a state; returns false (with `error` naming the field) when sizes do not match the
/// model (`joints`) or a value is not finite.
bool from_message(const msg::RobotState& in, std::size_t joints, FloatingBaseState& out, std::string& error);

/// Reads torques; false when the size is wrong or a value is not finite.
bool torques_from_message(const msg::JointTorques& in, Eigen::VectorXd& tau, std::string& error);

}  // namespace mindstep::plant
