# The Simbody plant with the HRP-2-class model standing on flat ground.
plant:
  robot: ../../models/hrp2/robot.yaml
  scene: ../../models/scenes/flat_ground.yaml
  robot_id: hrp2
  mode: realtime
