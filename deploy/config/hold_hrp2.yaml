# Test torque publisher: holds HRP-2's half-sitting posture on both soles.
hold:
  robot: ../../models/hrp2/robot.yaml
  robot_id: hrp2
  mode: realtime
  surfaces: [LeftSole, RightSole]
