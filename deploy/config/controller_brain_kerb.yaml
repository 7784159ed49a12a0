# The whole-body controller of Figure 9 with a brain: stair_kerb's one-step plan; with the
# default way-point (h = 0.10 m) the swing foot stalls against the kerb, and the user's decoded
# "up" commands (δh = 5 mm each) lift it over. Commands act at their EEG time.
controller:
  robot: ../../models/hrp2/robot.yaml
  scene: ../../models/scenes/stair_kerb.yaml
  plan_file: ../../models/plans/stair_kerb.yaml
  robot_id: hrp2
  mode: lockstep
  use_decoder: true
  command_clock: eeg
  decoder_timeout_s: 600
  exit_after_done_s: 2.0
  give_up_after_s: 60.0
  summary_file: brain_kerb_summary.yaml
  waypoint: {height: 0.10, height_step: 0.005, min_height: 0.02, max_height: 0.40}
