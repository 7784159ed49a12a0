# Three 0.15 m steps (tops at 0.15, 0.30, 0.45 m), the first face 0.2655 m in front of the toes
# (x = 0.40 m). Treads 0.35 m deep (a 0.23 m foot plus 0.12 m), the top landing 0.50 m deep;
# all 1.0 m wide. Each step is a separate box from the floor to its tread.
name: three_stairs
bodies:
  - name: floor
    half_extents: [5.0, 5.0, 0.05]
    pose: {xyz: [0, 0, -0.05]}
    rgb: [0.55, 0.55, 0.52]
  - name: step1
    half_extents: [0.175, 0.5, 0.075]
    pose: {xyz: [0.575, 0, 0.075]}
    rgb: [0.72, 0.55, 0.38]
  - name: step2
    half_extents: [0.175, 0.5, 0.15]
    pose: {xyz: [0.925, 0, 0.15]}
    rgb: [0.66, 0.5, 0.34]
  - name: step3
    half_extents: [0.25, 0.5, 0.225]
    pose: {xyz: [1.35, 0, 0.225]}
    rgb: [0.6, 0.45, 0.3]
surfaces:
  - name: floor_top
    body: floor
    pose: {xyz: [0, 0, 0.05]}
    half_x: 5.0
    half_y: 5.0
    friction: 0.7
  - name: step1_top
    body: step1
    pose: {xyz: [0, 0, 0.075]}
    half_x: 0.175
    half_y: 0.5
    friction: 0.7
  - name: step2_top
    body: step2
    pose: {xyz: [0, 0, 0.15]}
    half_x: 0.175
    half_y: 0.5
    friction: 0.7
  - name: step3_top
    body: step3
    pose: {xyz: [0, 0, 0.225]}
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
    - {robot: LeftSole, scene: step3_top, xy: [0, 0.095], yaw: 0}
    - {robot: RightSole, scene: step3_top, xy: [0, -0.095], yaw: 0}
