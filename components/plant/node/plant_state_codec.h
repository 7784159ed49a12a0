#pragma once
// The plant's RobotState publisher side: the simulation's state, contact wrenches included, as the
// sample a robot driver would publish. Readers use dynamics/codec/robot_state_codec.h.

#include <string>

#include "mindstep/msg/RobotState.h"
#include "plant/plant_simulation.h"

namespace mindstep::plant {

/// Fills `out` (no allocation once its sequences have grown to size).
void to_message(const PlantState& state, const std::string& robot_id, msg::RobotState& out);

}  // namespace mindstep::plant
