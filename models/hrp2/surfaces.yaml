# Contact surfaces of the HRP-2-class robot (format: models/FORMAT.md). Frame of each pose: the
# link frame; surface z axis = outward normal; rectangle centred on the surface origin.
# rpy [3.141592653589793, 0, 0] turns z downward (out of the sole) and keeps x forward;
# rpy [0, -1.5707963267948966, 0] turns z to the link's -x and x along the link's +z.
surfaces:
  # Sole bottom (the 0.23 x 0.14 m foot box's lower face, 0.105 m below the ankle).
  - name: LeftSole
    link: LLEG_LINK5
    pose: {xyz: [0.01, 0, -0.105], rpy: [3.141592653589793, 0, 0]}
    half_x: 0.115
    half_y: 0.07
  - name: RightSole
    link: RLEG_LINK5
    pose: {xyz: [0.01, 0, -0.105], rpy: [3.141592653589793, 0, 0]}
    half_x: 0.115
    half_y: 0.07
  # Palm: the hand box's -x face (faces backward with the arm hanging; downward once the wrist
  # pitches the hand forward or the arm reaches forward), slightly inset from the face edges.
  - name: LeftPalm
    link: LARM_LINK5
    pose: {xyz: [-0.02, 0, -0.065], rpy: [0, -1.5707963267948966, 0]}
    half_x: 0.045
    half_y: 0.035
  - name: RightPalm
    link: RARM_LINK5
    pose: {xyz: [-0.02, 0, -0.065], rpy: [0, -1.5707963267948966, 0]}
    half_x: 0.045
    half_y: 0.035
  # Forearm: the forearm box's -x face (the underside when the elbow is flexed 90 degrees).
  - name: LeftForearm
    link: LARM_LINK3
    pose: {xyz: [-0.04, 0, -0.125], rpy: [0, -1.5707963267948966, 0]}
    half_x: 0.09
    half_y: 0.035
  - name: RightForearm
    link: RARM_LINK3
    pose: {xyz: [-0.04, 0, -0.125], rpy: [0, -1.5707963267948966, 0]}
    half_x: 0.09
    half_y: 0.035
