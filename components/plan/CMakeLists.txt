# The contact plan: the planner's output and the controller's input (the contact-transition
# sequence with a posture per state), its file format and its validation against a robot and a
# scene. Shared layer below planner and controller, which never include each other.
if(NOT TARGET mindstep_robot)
  message(STATUS "mindstep_plan: skipped (needs mindstep_robot)")
  return()
endif()

add_library(mindstep_plan STATIC contact_plan.cc contact_plan.h)
mindstep_expose_headers(mindstep_plan plan)
target_link_libraries(mindstep_plan PUBLIC mindstep_robot Eigen3::Eigen PRIVATE mindstep_options)

# ContactPlan <-> the ContactPlan topic. Apart from mindstep_plan so that the cores stay free of DDS.
if(TARGET mindstep_idl)
  add_library(mindstep_plan_codec STATIC codec/contact_plan_codec.cc codec/contact_plan_codec.h)
  target_link_libraries(mindstep_plan_codec PUBLIC mindstep_plan mindstep_idl PRIVATE mindstep_options)
endif()
