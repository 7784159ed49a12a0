# The whole-body controller process.
if(NOT TARGET mindstep_dynamics_codec OR NOT TARGET mindstep_plan_codec OR NOT TARGET mindstep_qp)
  return()
endif()
add_library(mindstep_controller_node STATIC controller_node_config.cc controller_node.cc
  controller_run_summary.cc controller_status_message.cc)
target_link_libraries(mindstep_controller_node PUBLIC mindstep_controller mindstep_plan_codec
  mindstep_dynamics_codec mindstep_idl mindstep_common mindstep_runtime
  PRIVATE mindstep_options)

add_executable(mindstep-controller controller_main.cc)
target_link_libraries(mindstep-controller PRIVATE mindstep_controller_node mindstep_options)
