#pragma once
// The controller's ControllerStatus sample (idl/ControllerStatus.idl) from one tick's output: what
// a monitor, a user model or the scripted decoder sees of the FSM, the way-point and the QP.

#include <cstdint>

#include "controller/whole_body_controller.h"
#include "mindstep/msg/ControllerStatus.h"
#include "robot/robot_model.h"

namespace mindstep::controller {

/// The message's FSM state: a pause or a stall reported before the phase.
msg::FsmState fsm_state(const FsmOutput& f);

/// Decoder commands as the status reports them.
struct CommandCounts {
  int last = 0;  ///< the last applied c_t
  std::uint64_t applied = 0, clipped = 0;
};

/// Fills every field but the ids and time stamps.
void fill_status(const WholeBodyControllerOutput& out, const robot::RobotModel& model,
                 const CommandCounts& commands, msg::ControllerStatus& status);

}  // namespace mindstep::controller
