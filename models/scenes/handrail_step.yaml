# A 0.30 m step (twice the paper's, half the leg length; face at x = 0.40 m, 0.50 m deep) with a
# handrail on the robot's left: a 0.12 m wide, 0.05 m thick rail whose top is 0.80 m above the
# floor, centred at y = 0.46 m, running from x = -0.20 to 1.20 m on two posts. The left palm can
# press on the rail top (reach from the half-sitting shoulder: about 0.48 m of the arm's 0.565 m)
# to add a third support while a foot is lifted onto the step.
name: handrail_step
bodies:
  - name: floor
    half_extents: [5.0, 5.0, 0.05]
    pose: {xyz: [0, 0, -0.05]}
    rgb: [0.55, 0.55, 0.52]
  - name: step
    half_extents: [0.25, 0.5, 0.15]
    pose: {xyz: [0.65, 0, 0.15]}
    rgb: [0.72, 0.55, 0.38]
  - name: rail
    half_extents: [0.7, 0.06, 0.025]
    pose: {xyz: [0.5, 0.46, 0.775]}
    rgb: [0.35, 0.35, 0.38]
  - name: rail_post_back
    half_extents: [0.02, 0.02, 0.375]
    pose: {xyz: [-0.15, 0.46, 0.375]}
    rgb: [0.35, 0.35, 0.38]
  - name: rail_post_front
    half_extents: [0.02, 0.02, 0.375]
    pose: {xyz: [1.15, 0.46, 0.375]}
    rgb: [0.35, 0.35, 0.38]
surfaces:
  - name: floor_top
    body: floor
    pose: {xyz: [0, 0, 0.05]}
    half_x: 5.0
    half_y: 5.0
    friction: 0.7
  - name: step_top
    body: step
    pose: {xyz: [0, 0, 0.15]}
    half_x: 0.25
    half_y: 0.5
    friction: 0.7
  - name: rail_top
    body: rail
    pose: {xyz: [0, 0, 0.025]}
    half_x: 0.7
    half_y: 0.06
    friction: 0.6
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
