# Figure 9 variant: a 0.15 m step whose front edge carries a kerb (an upstand) 0.03 m thick
# and 0.14 m above the tread, face at x = 0.25 m (0.115 m in front of the toes). The default
# way-point (eq. 8) sits h = 0.10 m above the goal plane, the tread; the kerb's top is 0.04 m
# higher. The swing foot rises against the kerb face, held off it by the collision velocity
# damper, until the sole reaches the way-point's height, where the attraction of the way-point
# is horizontal, straight into the damper: a stall (the equilibrium of attractive and repulsive
# fields of §5). Raising the way-point above the kerb top by "up" commands lets the foot slide
# up the face and over. On a plain step no default way-point stalls this way, since eq. 8
# measures h from the goal surface itself (models/README.md).
name: stair_kerb
bodies:
  - name: floor
    half_extents: [5.0, 5.0, 0.05]
    pose: {xyz: [0, 0, -0.05]}
    rgb: [0.55, 0.55, 0.52]
  - name: step
    half_extents: [0.25, 0.5, 0.075]
    pose: {xyz: [0.5, 0, 0.075]}
    rgb: [0.72, 0.55, 0.38]
  - name: kerb
    half_extents: [0.015, 0.5, 0.07]
    pose: {xyz: [0.265, 0, 0.22]}
    rgb: [0.6, 0.45, 0.3]
surfaces:
  - name: floor_top
    body: floor
    pose: {xyz: [0, 0, 0.05]}
    half_x: 5.0
    half_y: 5.0
    friction: 0.7
  # The tread behind the kerb: x from 0.28 to 0.75 m.
  - name: step_top
    body: step
    pose: {xyz: [0.015, 0, 0.075]}
    half_x: 0.235
    half_y: 0.5
    friction: 0.7
robot:
  base_pose: {xyz: [0, 0, 0.648702], rpy: [0, 0, 0]}
  posture: half_sitting
  contacts:
    - {robot: LeftSole, scene: floor_top}
    - {robot: RightSole, scene: floor_top}
# Goal: both soles 0.04 m behind the kerb (sole centres at x = 0.435 m).
goal:
  contacts:
    - {robot: LeftSole, scene: step_top, xy: [-0.08, 0.095], yaw: 0}
    - {robot: RightSole, scene: step_top, xy: [-0.08, -0.095], yaw: 0}
