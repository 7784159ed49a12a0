# The whole-body controller on the Figure 9 step (stair_kerb) with its one-step plan. With the
# default way-point (h = 0.10 m) the swing foot stalls against the kerb and the controller
# reports it; the decoder's "up" commands (eq. 9, δh = 5 mm each) lift the way-point over it.
controller:
  robot: ../../models/hrp2/robot.yaml
  scene: ../../models/scenes/stair_kerb.yaml
  plan_file: ../../models/plans/stair_kerb.yaml
  robot_id: hrp2
  mode: lockstep
  use_decoder: true
  exit_after_done_s: 2.0   # hold the final double support for 2 s, then print the summary
  give_up_after_s: 60.0    # a stall nobody answers ends the run (exit 1, outcome "stalled")
  summary_file: kerb_summary.yaml
  waypoint: {height: 0.10, height_step: 0.005, min_height: 0.02, max_height: 0.40}
