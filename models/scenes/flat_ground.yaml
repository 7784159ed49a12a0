# Flat floor only (format: models/FORMAT.md). The floor is a 10 x 10 x 0.1 m box whose top is z = 0.
name: flat_ground
bodies:
  - name: floor
    half_extents: [5.0, 5.0, 0.05]
    pose: {xyz: [0, 0, -0.05]}
    rgb: [0.55, 0.55, 0.52]
surfaces:
  - name: floor_top
    body: floor
    pose: {xyz: [0, 0, 0.05]}
    half_x: 5.0
    half_y: 5.0
    friction: 0.7
robot:
  base_pose: {xyz: [0, 0, 0.648702], rpy: [0, 0, 0]}
  posture: half_sitting
  contacts:
    - {robot: LeftSole, scene: floor_top}
    - {robot: RightSole, scene: floor_top}
