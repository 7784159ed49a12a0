#include "controller/node/controller_status_message.h"

namespace mindstep::controller {

msg::FsmState fsm_state(const FsmOutput& f) {
  if (f.paused) return msg::FSM_HOLD;
  if (f.stalled) return msg::FSM_STALLED;
  switch (f.phase) {
    case FsmPhase::ShiftCom:
      return msg::FSM_SHIFT_COM;
    case FsmPhase::MoveToWaypoint:
      return msg::FSM_MOVE_TO_WAYPOINT;
    case FsmPhase::MoveToGoal:
      return msg::FSM_MOVE_TO_GOAL;
    case FsmPhase::Done:
      return msg::FSM_DONE;
  }
  return msg::FSM_IDLE;
}

void fill_status(const WholeBodyControllerOutput& out, const robot::RobotModel& model,
                 const CommandCounts& commands, msg::ControllerStatus& status) {
  const FsmOutput& f = out.fsm;
  status.fsm_state(fsm_state(f));
  status.plan_state_index(static_cast<std::uint32_t>(f.target_state));
  status.moving_surface(f.moving_surface >= 0
                            ? model.surfaces[static_cast<std::size_t>(f.moving_surface)].name
                            : std::string());
  status.waypoint({f.waypoint.x(), f.waypoint.y(), f.waypoint.z()});
  status.waypoint_height(f.waypoint_height);
  status.threshold_point({f.threshold_point.x(), f.threshold_point.y(), f.threshold_point.z()});
  status.threshold_normal({f.threshold_normal.x(), f.threshold_normal.y(), f.threshold_normal.z()});
  status.com_error(out.qp.com_error);
  status.link_position_error(out.qp.moving_position_error);
  status.link_orientation_error(out.qp.moving_orientation_error);
  status.posture_error(0.0);
  status.solve_time_us(out.qp.solve_time * 1e6);
  status.qp_iterations(static_cast<std::uint32_t>(out.qp.iterations));
  status.qp_status(static_cast<std::int32_t>(out.qp.qp_status));
  status.last_command(static_cast<std::int16_t>(commands.last));
  status.commands_applied(static_cast<std::uint32_t>(commands.applied));
  status.commands_clipped(static_cast<std::uint32_t>(commands.clipped));
  status.commands_up(static_cast<std::uint32_t>(commands.up));
  status.commands_down(static_cast<std::uint32_t>(commands.down));
  status.command_source_time_ns(commands.last_source_time_ns);
  status.command_eeg_publish_time_ns(commands.last_eeg_publish_ns);
  status.command_p_plus(commands.last_p_plus);
  status.decoder_p_plus(commands.decoder_p_plus);
  status.decoder_status(static_cast<std::int16_t>(commands.decoder_status));
  status.stalled(f.stalled);
  status.touching_down(f.phase == FsmPhase::MoveToGoal);
  status.held_for_operator(f.held_for_operator);
  status.link_position({f.moving_position.x(), f.moving_position.y(), f.moving_position.z()});
}

}  // namespace mindstep::controller
