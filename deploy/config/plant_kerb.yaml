# The Simbody plant in front of the Figure 9 step: stair_kerb, a 0.15 m step whose front edge
# carries a kerb 0.04 m taller than the default way-point (models/scenes/stair_kerb.yaml).
# Lockstep, as the stair climb: each state waits for the torque that answers it.
plant:
  robot: ../../models/hrp2/robot.yaml
  scene: ../../models/scenes/stair_kerb.yaml
  robot_id: hrp2
  mode: lockstep
  torque_timeout_s: 10
  final_state_file: kerb_final_state.txt
