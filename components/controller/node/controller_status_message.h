#pragma once
// The controller's ControllerStatus sample (idl/ControllerStatus.idl) from one tick's output: what
// a monitor, a user model or the scripted decoder sees of the FSM, the way-point and the QP.

#include <cstdint>

#include "controller/node/controller_run_summary.h"
#include "controller/whole_body_controller.h"
#include "mindstep/msg/ControllerStatus.h"
#include "robot/robot_model.h"

namespace mindstep::controller {

/// The message's FSM state: a pause or a stall reported before the phase.
msg::FsmState fsm_state(const FsmOutput& f);

/// Fills every field but the ids and time stamps.
void fill_status(const WholeBodyControllerOutput& out, const robot::RobotModel& model,
                 const CommandCounts& commands, msg::ControllerStatus& status);

}  // namespace mindstep::controller
