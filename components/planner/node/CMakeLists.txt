# The planner process: maps PlanRequest / ContactPlan onto the DDS-free contact-transition search.
if(NOT TARGET mindstep_planner OR NOT TARGET mindstep_runtime OR NOT TARGET mindstep_plan_codec)
  return()
endif()
add_library(mindstep_planner_node STATIC planner_node_config.cc planner_node_config.h
  plan_message.cc plan_message.h)
target_link_libraries(mindstep_planner_node PUBLIC mindstep_planner mindstep_plan_codec
  mindstep_idl mindstep_common mindstep_options)

add_executable(mindstep-planner planner_main.cc)
target_link_libraries(mindstep-planner PRIVATE mindstep_planner_node mindstep_runtime mindstep_options)
