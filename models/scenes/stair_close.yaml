# Figure 9 variant: a taller (0.20 m) step whose front face is only 0.10 m in front of the toes
# (face at x = 0.235 m). With the default way-point (eq. 8; h = 0.10 m) the swing foot heads for a
# point above the middle of the path, and the toe reaches the step face while the sole is still
# about 0.13 m high: the collision-avoidance constraint stops the foot against the face, and the
# brain command has to raise the way-point (models/README.md works the numbers).
name: stair_close
bodies:
  - name: floor
    half_extents: [5.0, 5.0, 0.05]
    pose: {xyz: [0, 0, -0.05]}
    rgb: [0.55, 0.55, 0.52]
  - name: step
    half_extents: [0.25, 0.5, 0.1]
    pose: {xyz: [0.485, 0, 0.1]}
    rgb: [0.72, 0.55, 0.38]
surfaces:
  - name: floor_top
    body: floor
    pose: {xyz: [0, 0, 0.05]}
    half_x: 5.0
    half_y: 5.0
    friction: 0.7
  - name: step_top
    body: step
    pose: {xyz: [0, 0, 0.1]}
    half_x: 0.25
    half_y: 0.5
    friction: 0.7
robot:
  base_pose: {xyz: [0, 0, 0.648702], rpy: [0, 0, 0]}
  posture: half_sitting
  contacts:
    - {robot: LeftSole, scene: floor_top}
    - {robot: RightSole, scene: floor_top}
goal:
  contacts:
    - {robot: LeftSole, scene: step_top, xy: [0, 0.095], yaw: 0}
    - {robot: RightSole, scene: step_top, xy: [0, -0.095], yaw: 0}
