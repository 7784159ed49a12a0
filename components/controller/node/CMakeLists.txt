# The whole-body controller process.
if(NOT TARGET mindstep_dynamics_codec OR NOT TARGET mindstep_plan_codec OR NOT TARGET mindstep_qp)
  return()
endif()
add_library(mindstep_controller_node STATIC controller_node_config.cc)
target_link_libraries(mindstep_controller_node PUBLIC mindstep_controller mindstep_plan_codec
  mindstep_dynamics_codec mindstep_idl mindstep_common
  PRIVATE mindstep_options)

add_executable(mindstep-controller controller_main.cc)
target_link_libraries(mindstep-controller PRIVATE mindstep_controller_node mindstep_runtime
  mindstep_options)
