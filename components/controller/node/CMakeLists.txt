# The whole-body controller process.
if(NOT TARGET mindstep_plant_node OR NOT TARGET mindstep_qp)
  return()
endif()
add_library(mindstep_controller_node STATIC controller_node_config.cc contact_plan_codec.cc)
target_link_libraries(mindstep_controller_node PUBLIC mindstep_controller mindstep_idl mindstep_common
  PRIVATE mindstep_options)

add_executable(mindstep-controller controller_main.cc)
target_link_libraries(mindstep-controller PRIVATE mindstep_controller_node mindstep_plant_node
  mindstep_runtime mindstep_options)
