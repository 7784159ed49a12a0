# Plant core: Simbody model of the robot (also used by the controller for its dynamics queries),
# compliant contact with the scene, fixed-step simulation. No DDS here.
if(NOT TARGET mindstep_robot)
  message(STATUS "mindstep_plant: skipped (needs mindstep_robot)")
  return()
endif()

add_library(mindstep_plant STATIC
  floating_base_state.h
  joint_forces.cc joint_forces.h
  simbody_robot.cc simbody_robot.h
  contact_model.cc contact_model.h
  external_push.cc external_push.h
  plant_simulation.cc plant_simulation.h
  standing_controller.cc standing_controller.h)
target_include_directories(mindstep_plant PUBLIC ${PROJECT_SOURCE_DIR}/components)
# Simbody's headers are not warning-clean under -Wpedantic; treat them as system headers.
target_include_directories(mindstep_plant SYSTEM PUBLIC ${Simbody_INCLUDE_DIR})
target_link_libraries(mindstep_plant
  PUBLIC mindstep_robot SimTKsimbody SimTKmath SimTKcommon Eigen3::Eigen
  PRIVATE mindstep_options)
set_target_properties(mindstep_plant PROPERTIES POSITION_INDEPENDENT_CODE ON)
