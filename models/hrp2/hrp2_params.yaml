# Parameters of the project's HRP-2-class humanoid. Source of truth for models/hrp2/hrp2.urdf:
#   mindstep_urdfgen --params models/hrp2/hrp2_params.yaml --output models/hrp2/hrp2.urdf
# Facts (joint names, order, limits, leg lengths, half-sitting, 1.54 m, 58 kg) come from
# HRP2_FACTS.md; every estimate (masses, shapes, effort limits, damping) is listed with its basis
# in models/README.md.
#
# Frames: at q = 0 every joint frame is parallel to the root (WAIST) frame: x forward, y left,
# z up. WAIST's origin is on the hip pitch axes (hip yaw/roll/pitch axes intersect there).
# Each link is one primitive (box / cylinder / sphere), used as visual, collision and mass shape:
# the link's centre of mass is the primitive's centre, its inertia the solid-primitive formula.
# Units: m, kg, rad, N·m, rad/s, N·m·s/rad.
# Joint order below = URDF document order = wire order of q/u/torques:
#   CHEST, HEAD, LARM, RARM, LLEG, RLEG (the order of the LAAS URDF / pinocchio, HRP2_FACTS.md §2).
name: hrp2
total_mass: 58.0
materials:
  - {name: white, rgba: [0.92, 0.92, 0.94, 1]}
  - {name: grey, rgba: [0.45, 0.47, 0.5, 1]}
  - {name: blue, rgba: [0.2, 0.35, 0.75, 1]}
  - {name: dark, rgba: [0.15, 0.15, 0.17, 1]}
root_link:
  name: WAIST
  mass: 8.236
  shape: {type: box, size: [0.18, 0.30, 0.21], xyz: [0, 0, 0.135]}
  material: white
joints:
  # chest yaw (ty)
  - name: CHEST_JOINT0
    parent: WAIST
    xyz: [0, 0, 0.28]
    axis: [0, 0, 1]
    limits: {lower: -0.785398, upper: 0.785398, effort: 150, velocity: 4.4}
    dynamics: {damping: 0.2, friction: 0.1}
    child:
      name: CHEST_LINK0
      mass: 1
      shape: {type: cylinder, radius: 0.06, length: 0.06, axis: z, xyz: [0, 0, 0]}
      material: grey
  # chest pitch (tp)
  - name: CHEST_JOINT1
    parent: CHEST_LINK0
    xyz: [0, 0, 0]
    axis: [0, 1, 0]
    limits: {lower: -0.0872665, upper: 1.0472, effort: 200, velocity: 2.4}
    dynamics: {damping: 0.2, friction: 0.1}
    child:
      name: CHEST_LINK1
      mass: 15.99
      shape: {type: box, size: [0.24, 0.34, 0.34], xyz: [0, 0, 0.21]}
      material: white
  # neck yaw (hy)
  - name: HEAD_JOINT0
    parent: CHEST_LINK1
    xyz: [0, 0, 0.4]
    axis: [0, 0, 1]
    limits: {lower: -0.785398, upper: 0.78539, effort: 20, velocity: 6.88}
    dynamics: {damping: 0.05, friction: 0.02}
    child:
      name: HEAD_LINK0
      mass: 0.4
      shape: {type: cylinder, radius: 0.035, length: 0.05, axis: z, xyz: [0, 0, 0.025]}
      material: grey
  # neck pitch (hp); head top at 1.54 m standing straight
  - name: HEAD_JOINT1
    parent: HEAD_LINK0
    xyz: [0, 0, 0.05]
    axis: [0, 1, 0]
    limits: {lower: -0.523599, upper: 0.785398, effort: 20, velocity: 6.88}
    dynamics: {damping: 0.05, friction: 0.02}
    child:
      name: HEAD_LINK1
      mass: 4.298
      shape: {type: box, size: [0.2, 0.17, 0.16], xyz: [0.01, 0, 0.025]}
      material: white
  # left shoulder pitch (lsp)
  - name: LARM_JOINT0
    parent: CHEST_LINK1
    xyz: [0, 0.25, 0.3]
    axis: [0, 1, 0]
    limits: {lower: -3.14159, upper: 1.0472, effort: 80, velocity: 4.17}
    dynamics: {damping: 0.05, friction: 0.02}
    child:
      name: LARM_LINK0
      mass: 0.3
      shape: {type: cylinder, radius: 0.05, length: 0.08, axis: y, xyz: [0, 0, 0]}
      material: grey
  # shoulder roll (lsr)
  - name: LARM_JOINT1
    parent: LARM_LINK0
    xyz: [0, 0, 0]
    axis: [1, 0, 0]
    limits: {lower: -0.174533, upper: 1.65806, effort: 80, velocity: 2.42}
    dynamics: {damping: 0.05, friction: 0.02}
    child:
      name: LARM_LINK1
      mass: 0.3
      shape: {type: sphere, radius: 0.045, xyz: [0, 0, 0]}
      material: grey
  # shoulder yaw (lsy); upper arm 0.25 m
  - name: LARM_JOINT2
    parent: LARM_LINK1
    xyz: [0, 0, 0]
    axis: [0, 0, 1]
    limits: {lower: -1.6057, upper: 1.6057, effort: 50, velocity: 4.16}
    dynamics: {damping: 0.05, friction: 0.02}
    child:
      name: LARM_LINK2
      mass: 1.024
      shape: {type: cylinder, radius: 0.045, length: 0.18, axis: z, xyz: [0, 0, -0.13]}
      material: white
  # elbow (le); forearm 0.25 m, forearm contact surface on its -x face
  - name: LARM_JOINT3
    parent: LARM_LINK2
    xyz: [0, 0, -0.25]
    axis: [0, 1, 0]
    limits: {lower: -2.3911, upper: 0.0349066, effort: 60, velocity: 2.24}
    dynamics: {damping: 0.05, friction: 0.02}
    child:
      name: LARM_LINK3
      mass: 0.928
      shape: {type: box, size: [0.08, 0.08, 0.2], xyz: [0, 0, -0.125]}
      material: white
  # wrist yaw (lwy)
  - name: LARM_JOINT4
    parent: LARM_LINK3
    xyz: [0, 0, -0.25]
    axis: [0, 0, 1]
    limits: {lower: -1.6057, upper: 1.6057, effort: 30, velocity: 4.73}
    dynamics: {damping: 0.05, friction: 0.02}
    child:
      name: LARM_LINK4
      mass: 0.05
      shape: {type: cylinder, radius: 0.03, length: 0.03, axis: z, xyz: [0, 0, 0]}
      material: grey
  # wrist pitch (lwp); hand, palm contact surface on its -x face
  - name: LARM_JOINT5
    parent: LARM_LINK4
    xyz: [0, 0, 0]
    axis: [0, 1, 0]
    limits: {lower: -1.6057, upper: 1.6057, effort: 30, velocity: 6.64}
    dynamics: {damping: 0.05, friction: 0.02}
    child:
      name: LARM_LINK5
      mass: 0.248
      shape: {type: box, size: [0.04, 0.08, 0.1], xyz: [0, 0, -0.065]}
      material: dark
  # gripper (lh): one finger hinged at the hand tip, closes toward the palm for q > 0
  - name: LARM_JOINT6
    parent: LARM_LINK5
    xyz: [0, 0, -0.115]
    axis: [0, 1, 0]
    limits: {lower: -1, upper: 1, effort: 10, velocity: 2.77}
    dynamics: {damping: 0.01, friction: 0.005}
    child:
      name: LARM_LINK6
      mass: 0.05
      shape: {type: box, size: [0.02, 0.06, 0.05], xyz: [0.01, 0, -0.025]}
      material: dark
  # right shoulder pitch (rsp)
  - name: RARM_JOINT0
    parent: CHEST_LINK1
    xyz: [0, -0.25, 0.3]
    axis: [0, 1, 0]
    limits: {lower: -3.14159, upper: 1.0472, effort: 80, velocity: 4.17}
    dynamics: {damping: 0.05, friction: 0.02}
    child:
      name: RARM_LINK0
      mass: 0.3
      shape: {type: cylinder, radius: 0.05, length: 0.08, axis: y, xyz: [0, 0, 0]}
      material: grey
  # shoulder roll (rsr)
  - name: RARM_JOINT1
    parent: RARM_LINK0
    xyz: [0, 0, 0]
    axis: [1, 0, 0]
    limits: {lower: -1.65806, upper: 0.174533, effort: 80, velocity: 2.42}
    dynamics: {damping: 0.05, friction: 0.02}
    child:
      name: RARM_LINK1
      mass: 0.3
      shape: {type: sphere, radius: 0.045, xyz: [0, 0, 0]}
      material: grey
  # shoulder yaw (rsy); upper arm 0.25 m
  - name: RARM_JOINT2
    parent: RARM_LINK1
    xyz: [0, 0, 0]
    axis: [0, 0, 1]
    limits: {lower: -1.6057, upper: 1.6057, effort: 50, velocity: 4.16}
    dynamics: {damping: 0.05, friction: 0.02}
    child:
      name: RARM_LINK2
      mass: 1.024
      shape: {type: cylinder, radius: 0.045, length: 0.18, axis: z, xyz: [0, 0, -0.13]}
      material: white
  # elbow (re); forearm 0.25 m, forearm contact surface on its -x face
  - name: RARM_JOINT3
    parent: RARM_LINK2
    xyz: [0, 0, -0.25]
    axis: [0, 1, 0]
    limits: {lower: -2.3911, upper: 0.0349066, effort: 60, velocity: 2.24}
    dynamics: {damping: 0.05, friction: 0.02}
    child:
      name: RARM_LINK3
      mass: 0.928
      shape: {type: box, size: [0.08, 0.08, 0.2], xyz: [0, 0, -0.125]}
      material: white
  # wrist yaw (rwy)
  - name: RARM_JOINT4
    parent: RARM_LINK3
    xyz: [0, 0, -0.25]
    axis: [0, 0, 1]
    limits: {lower: -1.6057, upper: 1.6057, effort: 30, velocity: 4.73}
    dynamics: {damping: 0.05, friction: 0.02}
    child:
      name: RARM_LINK4
      mass: 0.05
      shape: {type: cylinder, radius: 0.03, length: 0.03, axis: z, xyz: [0, 0, 0]}
      material: grey
  # wrist pitch (rwp); hand, palm contact surface on its -x face
  - name: RARM_JOINT5
    parent: RARM_LINK4
    xyz: [0, 0, 0]
    axis: [0, 1, 0]
    limits: {lower: -1.6057, upper: 1.6057, effort: 30, velocity: 6.64}
    dynamics: {damping: 0.05, friction: 0.02}
    child:
      name: RARM_LINK5
      mass: 0.248
      shape: {type: box, size: [0.04, 0.08, 0.1], xyz: [0, 0, -0.065]}
      material: dark
  # gripper (rh): one finger hinged at the hand tip, closes toward the palm for q > 0
  - name: RARM_JOINT6
    parent: RARM_LINK5
    xyz: [0, 0, -0.115]
    axis: [0, 1, 0]
    limits: {lower: -1, upper: 1, effort: 10, velocity: 2.77}
    dynamics: {damping: 0.01, friction: 0.005}
    child:
      name: RARM_LINK6
      mass: 0.05
      shape: {type: box, size: [0.02, 0.06, 0.05], xyz: [0.01, 0, -0.025]}
      material: dark
  # left hip yaw (lhy); feet 0.19 m apart
  - name: LLEG_JOINT0
    parent: WAIST
    xyz: [0, 0.095, 0]
    axis: [0, 0, 1]
    limits: {lower: -0.523599, upper: 0.785398, effort: 80, velocity: 3.54}
    dynamics: {damping: 0.2, friction: 0.1}
    child:
      name: LLEG_LINK0
      mass: 0.5
      shape: {type: cylinder, radius: 0.04, length: 0.06, axis: z, xyz: [0, 0, 0.02]}
      material: grey
  # hip roll (lhr)
  - name: LLEG_JOINT1
    parent: LLEG_LINK0
    xyz: [0, 0, 0]
    axis: [1, 0, 0]
    limits: {lower: -0.349066, upper: 0.610865, effort: 150, velocity: 3.81}
    dynamics: {damping: 0.2, friction: 0.1}
    child:
      name: LLEG_LINK1
      mass: 0.8
      shape: {type: cylinder, radius: 0.045, length: 0.1, axis: x, xyz: [0, 0, 0]}
      material: grey
  # hip pitch (lhp); thigh 0.300 m
  - name: LLEG_JOINT2
    parent: LLEG_LINK1
    xyz: [0, 0, 0]
    axis: [0, 1, 0]
    limits: {lower: -2.18166, upper: 0.733038, effort: 200, velocity: 4.42}
    dynamics: {damping: 0.2, friction: 0.1}
    child:
      name: LLEG_LINK2
      mass: 5.8
      shape: {type: cylinder, radius: 0.055, length: 0.26, axis: z, xyz: [0, 0, -0.16]}
      material: white
  # knee (lk); shank 0.300 m
  - name: LLEG_JOINT3
    parent: LLEG_LINK2
    xyz: [0, 0, -0.3]
    axis: [0, 1, 0]
    limits: {lower: -0.0349066, upper: 2.61799, effort: 300, velocity: 3.98}
    dynamics: {damping: 0.2, friction: 0.1}
    child:
      name: LLEG_LINK3
      mass: 3.197
      shape: {type: cylinder, radius: 0.05, length: 0.25, axis: z, xyz: [0, 0, -0.145]}
      material: white
  # ankle pitch (lap)
  - name: LLEG_JOINT4
    parent: LLEG_LINK3
    xyz: [0, 0, -0.3]
    axis: [0, 1, 0]
    limits: {lower: -1.309, upper: 0.733038, effort: 200, velocity: 5.08}
    dynamics: {damping: 0.2, friction: 0.1}
    child:
      name: LLEG_LINK4
      mass: 0.3
      shape: {type: box, size: [0.07, 0.07, 0.06], xyz: [0, 0, -0.01]}
      material: grey
  # ankle roll (lar); foot: 0.23 x 0.14 m sole 0.105 m below the ankle
  - name: LLEG_JOINT5
    parent: LLEG_LINK4
    xyz: [0, 0, 0]
    axis: [1, 0, 0]
    limits: {lower: -0.610865, upper: 0.349066, effort: 120, velocity: 9.14}
    dynamics: {damping: 0.2, friction: 0.1}
    child:
      name: LLEG_LINK5
      mass: 0.541
      shape: {type: box, size: [0.23, 0.14, 0.06], xyz: [0.01, 0, -0.075]}
      material: blue
  # right hip yaw (rhy); feet 0.19 m apart
  - name: RLEG_JOINT0
    parent: WAIST
    xyz: [0, -0.095, 0]
    axis: [0, 0, 1]
    limits: {lower: -0.785398, upper: 0.523599, effort: 80, velocity: 3.54}
    dynamics: {damping: 0.2, friction: 0.1}
    child:
      name: RLEG_LINK0
      mass: 0.5
      shape: {type: cylinder, radius: 0.04, length: 0.06, axis: z, xyz: [0, 0, 0.02]}
      material: grey
  # hip roll (rhr)
  - name: RLEG_JOINT1
    parent: RLEG_LINK0
    xyz: [0, 0, 0]
    axis: [1, 0, 0]
    limits: {lower: -0.610865, upper: 0.349066, effort: 150, velocity: 3.81}
    dynamics: {damping: 0.2, friction: 0.1}
    child:
      name: RLEG_LINK1
      mass: 0.8
      shape: {type: cylinder, radius: 0.045, length: 0.1, axis: x, xyz: [0, 0, 0]}
      material: grey
  # hip pitch (rhp); thigh 0.300 m
  - name: RLEG_JOINT2
    parent: RLEG_LINK1
    xyz: [0, 0, 0]
    axis: [0, 1, 0]
    limits: {lower: -2.18166, upper: 0.733038, effort: 200, velocity: 4.42}
    dynamics: {damping: 0.2, friction: 0.1}
    child:
      name: RLEG_LINK2
      mass: 5.8
      shape: {type: cylinder, radius: 0.055, length: 0.26, axis: z, xyz: [0, 0, -0.16]}
      material: white
  # knee (rk); shank 0.300 m
  - name: RLEG_JOINT3
    parent: RLEG_LINK2
    xyz: [0, 0, -0.3]
    axis: [0, 1, 0]
    limits: {lower: -0.0349066, upper: 2.61799, effort: 300, velocity: 3.98}
    dynamics: {damping: 0.2, friction: 0.1}
    child:
      name: RLEG_LINK3
      mass: 3.197
      shape: {type: cylinder, radius: 0.05, length: 0.25, axis: z, xyz: [0, 0, -0.145]}
      material: white
  # ankle pitch (rap)
  - name: RLEG_JOINT4
    parent: RLEG_LINK3
    xyz: [0, 0, -0.3]
    axis: [0, 1, 0]
    limits: {lower: -1.309, upper: 0.733038, effort: 200, velocity: 5.08}
    dynamics: {damping: 0.2, friction: 0.1}
    child:
      name: RLEG_LINK4
      mass: 0.3
      shape: {type: box, size: [0.07, 0.07, 0.06], xyz: [0, 0, -0.01]}
      material: grey
  # ankle roll (rar); foot: 0.23 x 0.14 m sole 0.105 m below the ankle
  - name: RLEG_JOINT5
    parent: RLEG_LINK4
    xyz: [0, 0, 0]
    axis: [1, 0, 0]
    limits: {lower: -0.349066, upper: 0.610865, effort: 120, velocity: 9.14}
    dynamics: {damping: 0.2, friction: 0.1}
    child:
      name: RLEG_LINK5
      mass: 0.541
      shape: {type: box, size: [0.23, 0.14, 0.06], xyz: [0.01, 0, -0.075]}
      material: blue
