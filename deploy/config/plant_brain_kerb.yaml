# The Simbody plant of Figure 9 with a brain (deploy/brain_figure9.yaml): stair_kerb, lockstep;
# the first state waits for the decoder's calibration and training.
plant:
  robot: ../../models/hrp2/robot.yaml
  scene: ../../models/scenes/stair_kerb.yaml
  robot_id: hrp2
  mode: lockstep
  torque_timeout_s: 600
  final_state_file: brain_kerb_final_state.txt
