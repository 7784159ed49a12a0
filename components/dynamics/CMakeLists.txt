# Rigid-body dynamics of the robot: the Simbody model built from the URDF, the floating-base state,
# the passive joint forces. Shared layer below the plant (which simulates it) and the controller
# (which queries its mass matrix, Jacobians and bias forces), which never include each other.
if(NOT TARGET mindstep_robot)
  message(STATUS "mindstep_dynamics: skipped (needs mindstep_robot)")
  return()
endif()

add_library(mindstep_dynamics STATIC
  floating_base_state.h
  joint_forces.cc joint_forces.h
  simbody.h
  simbody_robot.cc simbody_robot.h)
mindstep_expose_headers(mindstep_dynamics dynamics)
target_include_directories(mindstep_dynamics SYSTEM PUBLIC ${Simbody_INCLUDE_DIR})
target_link_libraries(mindstep_dynamics
  PUBLIC mindstep_robot SimTKsimbody SimTKmath SimTKcommon Eigen3::Eigen
  PRIVATE mindstep_options)
set_target_properties(mindstep_dynamics PROPERTIES POSITION_INDEPENDENT_CODE ON)

# RobotState / JointTorques topics -> dynamics types, for every reader of those topics.
if(TARGET mindstep_idl)
  add_library(mindstep_dynamics_codec STATIC codec/robot_state_codec.cc codec/robot_state_codec.h)
  target_link_libraries(mindstep_dynamics_codec PUBLIC mindstep_dynamics mindstep_idl
    PRIVATE mindstep_options)
endif()
