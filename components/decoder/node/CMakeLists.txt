# The decoder process: maps EEG topics onto the DDS-free decoder core and publishes c_t.
add_library(mindstep_decoder_node STATIC decoder_config.cc decoder_config.h
  calibration_training.cc calibration_training.h decoder_run_summary.cc decoder_run_summary.h)
target_link_libraries(mindstep_decoder_node PUBLIC mindstep_decoder mindstep_common mindstep_options yaml-cpp)

add_executable(mindstep-decoder decoder_main.cc decoder_node.cc decoder_node.h)
target_link_libraries(mindstep-decoder PRIVATE mindstep_decoder_node mindstep_runtime mindstep_options)
