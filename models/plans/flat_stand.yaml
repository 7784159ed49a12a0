# Standing still in half-sitting on flat ground (scene 'flat_ground'): the initial state of
# stair_stand.yaml on a floor without the step (a single-state plan is done at once; the
# controller then holds the double support). Used by the push-standing test; format: README.md.
plan_id: flat_stand
robot: hrp2
scene: flat_ground
complete: true
report: "hand-written: the initial state of stair.yaml on flat ground"
joint_names: [CHEST_JOINT0, CHEST_JOINT1, HEAD_JOINT0, HEAD_JOINT1, LARM_JOINT0, LARM_JOINT1, LARM_JOINT2, LARM_JOINT3, LARM_JOINT4, LARM_JOINT5, LARM_JOINT6, RARM_JOINT0, RARM_JOINT1, RARM_JOINT2, RARM_JOINT3, RARM_JOINT4, RARM_JOINT5, RARM_JOINT6, LLEG_JOINT0, LLEG_JOINT1, LLEG_JOINT2, LLEG_JOINT3, LLEG_JOINT4, LLEG_JOINT5, RLEG_JOINT0, RLEG_JOINT1, RLEG_JOINT2, RLEG_JOINT3, RLEG_JOINT4, RLEG_JOINT5]
states:
  - transition: initial
    contacts:
      - {robot: LeftSole, scene: floor_top, xy: [0.0194904630937, 0.095], yaw: 0}
      - {robot: RightSole, scene: floor_top, xy: [0.0194904630937, -0.095], yaw: 0}
    base_position: [0, 0, 0.648702]
    base_orientation: [1, 0, 0, 0]
    joints: [0, 0, 0, 0, 0.261799, 0.17453, 0, -0.523599, 0, 0, 0.1, 0.261799, -0.17453, 0, -0.523599, 0, 0, 0.1, 0, 0, -0.453786, 0.872665, -0.418879, 0, 0, 0, -0.453786, 0.872665, -0.418879, 0]
    com: [0.021310657448, -1.19636101792e-19, 0.814321853009]
