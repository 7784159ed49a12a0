# The Simbody plant of the brain-steered stair climb (deploy/brain_stair.yaml): the paper's
# 0.15 m step, lockstep. The first state waits for the decoder's calibration and training
# (the controller answers it only once the decoder decides), hence the long torque timeout.
plant:
  robot: ../../models/hrp2/robot.yaml
  scene: ../../models/scenes/stair.yaml
  robot_id: hrp2
  mode: lockstep
  torque_timeout_s: 600
  final_state_file: brain_stair_final_state.txt
