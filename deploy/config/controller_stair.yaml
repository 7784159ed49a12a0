# The whole-body controller executing the Figure 5 plan (weight onto the right foot, left foot
# onto the step, weight onto the left foot, right foot onto the step) with the default way-point
# of eq. 8 (h = 0.10 m) and the decoder's commands of eq. 9 (δh = 5 mm) when a decoder runs.
controller:
  robot: ../../models/hrp2/robot.yaml
  scene: ../../models/scenes/stair.yaml
  plan_file: ../../models/plans/stair.yaml
  robot_id: hrp2
  mode: lockstep
  use_decoder: true
  exit_after_done_s: 2.0   # hold the final double support for 2 s, then print the summary
  give_up_after_s: 60.0
  summary_file: stair_summary.yaml
  waypoint: {height: 0.10, height_step: 0.005, min_height: 0.02, max_height: 0.40}
