# The Simbody plant: HRP-2-class model in front of the paper's 0.15 m step (Figure 4).
# Lockstep: every state waits for the torque that answers it (reproducible, as fast as the
# machine allows); switch to `mode: realtime` (and the controller too) for wall-clock pacing.
plant:
  robot: ../../models/hrp2/robot.yaml
  scene: ../../models/scenes/stair.yaml
  robot_id: hrp2
  mode: lockstep
  torque_timeout_s: 10
  final_state_file: stair_final_state.txt
