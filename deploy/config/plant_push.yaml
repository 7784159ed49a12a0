# The Simbody plant on flat ground with external pushes on the waist (the root link) (standing tests by hand:
# run a controller or mindstep-hold against it). `pushes` is a list; each entry is a constant
# force in the world frame on a point fixed to a link:
#   link        URDF link name (an unknown name is an error listing the robot's links)
#   start_s     start, s of simulated time since the plant started (>= 0)
#   duration_s  length of the window, s (>= 0); the window is rounded to whole plant steps
#   force_n     [fx, fy, fz], N, world frame (x forward, y left, z up); impulse = force_n * duration_s
#   point       [x, y, z], m, in the link frame (optional, default [0, 0, 0]: the link origin)
plant:
  robot: ../../models/hrp2/robot.yaml
  scene: ../../models/scenes/flat_ground.yaml
  robot_id: hrp2
  mode: realtime
  pushes:
    - {link: WAIST, start_s: 5.0, duration_s: 0.1, force_n: [60, 0, 0], point: [0, 0, 0]}     # 6 N·s forward
    - {link: WAIST, start_s: 10.0, duration_s: 0.1, force_n: [0, 60, 0], point: [0, 0, 0]}    # 6 N·s to the left
