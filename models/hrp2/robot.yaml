# Robot manifest of the project's HRP-2-class humanoid (format: models/FORMAT.md).
name: hrp2
urdf: hrp2.urdf
surfaces: surfaces.yaml
# Half-sitting (HRP2_FACTS.md §2, sot-hrp2 robot.py): root link (WAIST) origin 0.648702 m above
# the floor; left shoulder roll +0.17453 / right -0.17453 (abducted) as derived in the facts.
half_sitting:
  base_height: 0.648702
  joints:
    CHEST_JOINT0: 0
    CHEST_JOINT1: 0
    HEAD_JOINT0: 0
    HEAD_JOINT1: 0
    LARM_JOINT0: 0.261799
    LARM_JOINT1: 0.17453
    LARM_JOINT2: 0
    LARM_JOINT3: -0.523599
    LARM_JOINT4: 0
    LARM_JOINT5: 0
    LARM_JOINT6: 0.1
    RARM_JOINT0: 0.261799
    RARM_JOINT1: -0.17453
    RARM_JOINT2: 0
    RARM_JOINT3: -0.523599
    RARM_JOINT4: 0
    RARM_JOINT5: 0
    RARM_JOINT6: 0.1
    LLEG_JOINT0: 0
    LLEG_JOINT1: 0
    LLEG_JOINT2: -0.453786
    LLEG_JOINT3: 0.872665
    LLEG_JOINT4: -0.418879
    LLEG_JOINT5: 0
    RLEG_JOINT0: 0
    RLEG_JOINT1: 0
    RLEG_JOINT2: -0.453786
    RLEG_JOINT3: 0.872665
    RLEG_JOINT4: -0.418879
    RLEG_JOINT5: 0
# Non-adjacent link pairs that can meet during stepping and reaching; planner and controller keep
# them apart. None of them touches in half-sitting (tested).
self_collision_pairs:
  - [LLEG_LINK2, RLEG_LINK2]
  - [LLEG_LINK3, RLEG_LINK3]
  - [LLEG_LINK5, RLEG_LINK5]
  - [LLEG_LINK2, RLEG_LINK3]
  - [RLEG_LINK2, LLEG_LINK3]
  - [LLEG_LINK3, RLEG_LINK5]
  - [RLEG_LINK3, LLEG_LINK5]
  - [LLEG_LINK5, RLEG_LINK4]
  - [RLEG_LINK5, LLEG_LINK4]
  - [LARM_LINK3, CHEST_LINK1]
  - [RARM_LINK3, CHEST_LINK1]
  - [LARM_LINK5, CHEST_LINK1]
  - [RARM_LINK5, CHEST_LINK1]
  - [LARM_LINK3, WAIST]
  - [RARM_LINK3, WAIST]
  - [LARM_LINK5, WAIST]
  - [RARM_LINK5, WAIST]
  - [LARM_LINK3, LLEG_LINK2]
  - [RARM_LINK3, RLEG_LINK2]
  - [LARM_LINK5, LLEG_LINK2]
  - [RARM_LINK5, RLEG_LINK2]
  - [LARM_LINK5, RARM_LINK5]
  - [LARM_LINK5, HEAD_LINK1]
  - [RARM_LINK5, HEAD_LINK1]
