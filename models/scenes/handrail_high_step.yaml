# A step the legs alone cannot climb, beside a handrail the left palm can press on.
# The step is 0.56 m high (face at x = 0.40 m, 0.50 m deep, 1.0 m wide): with the rear sole still
# on the floor under the step's edge, the posture generator finds no posture with the weight on
# the sole on the step (the rear thigh meets the edge, or the CoM stays behind the sole), and the
# contact planner restricted to the soles finds no plan (tests/planner/contact_planner_test.cc;
# handrail_step's 0.30 m step the legs climb alone). The rail, as in handrail_step, has its top
# 0.80 m above the floor, centred at y = 0.46 m, from x = -0.20 to 1.20 m on two posts, but is
# 0.09 m wide, no wider than the palm is long: a palm laid across it (the planner's choice on a
# rail) has the wrist overhanging the rail's edge. Pressing on the rail behind its hip, the robot
# moves its weight onto the right sole on the step, brings the left one up and lets go standing on
# the step.
name: handrail_high_step
bodies:
  - name: floor
    half_extents: [5.0, 5.0, 0.05]
    pose: {xyz: [0, 0, -0.05]}
    rgb: [0.55, 0.55, 0.52]
  - name: step
    half_extents: [0.25, 0.5, 0.28]
    pose: {xyz: [0.65, 0, 0.28]}
    rgb: [0.72, 0.55, 0.38]
  - name: rail
    half_extents: [0.7, 0.045, 0.025]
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
    pose: {xyz: [0, 0, 0.28]}
    half_x: 0.25
    half_y: 0.5
    friction: 0.7
  - name: rail_top
    body: rail
    pose: {xyz: [0, 0, 0.025]}
    half_x: 0.7
    half_y: 0.045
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
