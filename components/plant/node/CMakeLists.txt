# The plant process (drop-in for the robot driver) and the hold process (test torque publisher).
if(NOT TARGET mindstep_plant)
  return()
endif()
add_library(mindstep_plant_node STATIC plant_node_config.cc plant_node_config.h plant_state_codec.cc
  plant_state_codec.h)
target_link_libraries(mindstep_plant_node PUBLIC mindstep_plant mindstep_dynamics_codec mindstep_idl
  mindstep_common mindstep_options)

add_executable(mindstep-plant plant_main.cc plant_node.cc plant_node.h final_state_file.cc
  final_state_file.h run_record.cc run_record.h torque_inbox.cc torque_inbox.h)
target_link_libraries(mindstep-plant PRIVATE mindstep_plant_node mindstep_runtime mindstep_options)

add_executable(mindstep-hold hold_main.cc)
target_link_libraries(mindstep-hold PRIVATE mindstep_plant_node mindstep_runtime mindstep_options)
