# The whole-body controller of the brain-steered stair climb: the Figure 5 plan, requested from
# the planner process (plan_file empty; models/plans/stair.yaml is the hand-written one); the
# transition
# to plan state 2 (the left foot onto the step, the first contact-adding one) is the
# brain-controlled phase: the foot holds at the way-point the user steers (eq. 8-9, δh = 5 mm)
# until the operator's next step, here the rule operator_after_s. Commands act at their EEG
# time (command_clock eeg), so the run is repeatable.
controller:
  robot: ../../models/hrp2/robot.yaml
  scene: ../../models/scenes/stair.yaml
  plan_file: 
  robot_id: hrp2
  mode: lockstep
  use_decoder: true
  command_clock: eeg
  decoder_timeout_s: 600
  exit_after_done_s: 2.0
  give_up_after_s: 120.0
  summary_file: brain_stair_summary.yaml
  waypoint: {height: 0.10, height_step: 0.005, min_height: 0.02, max_height: 0.40}
  fsm: {operator_state: 2, operator_after_s: 40.0}
