# Plant core: compliant contact with the scene and fixed-step simulation of the dynamics layer's
# Simbody robot. No DDS here.
if(NOT TARGET mindstep_dynamics)
  message(STATUS "mindstep_plant: skipped (needs mindstep_dynamics)")
  return()
endif()

add_library(mindstep_plant STATIC
  contact_model.cc contact_model.h
  external_push.cc external_push.h
  plant_simulation.cc plant_simulation.h
  standing_controller.cc standing_controller.h)
mindstep_expose_headers(mindstep_plant plant)
# Simbody's headers are not warning-clean under -Wpedantic; treat them as system headers.
target_link_libraries(mindstep_plant
  PUBLIC mindstep_dynamics mindstep_robot Eigen3::Eigen
  PRIVATE mindstep_options)
set_target_properties(mindstep_plant PROPERTIES POSITION_INDEPENDENT_CODE ON)
