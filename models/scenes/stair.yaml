# The paper's experiment (Figure 4): the robot stands in half-sitting on the floor in front of a
# 0.15 m step and must end standing on top of it. In the initial state the sole centres are at
# x = 0.0195 m and the toes at x = 0.1345 m; the step's front face is at x = 0.40 m (0.2655 m in
# front of the toes), its top is 0.50 m deep (more than twice the 0.23 m foot) and 1.0 m wide.
name: stair
bodies:
  - name: floor
    half_extents: [5.0, 5.0, 0.05]
    pose: {xyz: [0, 0, -0.05]}
    rgb: [0.55, 0.55, 0.52]
  - name: step
    half_extents: [0.25, 0.5, 0.075]
    pose: {xyz: [0.65, 0, 0.075]}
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
    pose: {xyz: [0, 0, 0.075]}
    half_x: 0.25
    half_y: 0.5
    friction: 0.7
robot:
  base_pose: {xyz: [0, 0, 0.648702], rpy: [0, 0, 0]}
  posture: half_sitting
  contacts:
    - {robot: LeftSole, scene: floor_top}
    - {robot: RightSole, scene: floor_top}
# Goal: both soles on the middle of the step top, feet 0.19 m apart as in half-sitting.
goal:
  contacts:
    - {robot: LeftSole, scene: step_top, xy: [0, 0.095], yaw: 0}
    - {robot: RightSole, scene: step_top, xy: [0, -0.095], yaw: 0}
