# The scripted-decoder process: publishes the script's c_t as DecoderOutput at 128 Hz, driven by
# the controller's status.
add_library(mindstep_scripted_decoder_node STATIC scripted_decoder_config.cc scripted_decoder_config.h)
target_link_libraries(mindstep_scripted_decoder_node PUBLIC mindstep_scripted_decoder mindstep_common
  mindstep_options)

add_executable(mindstep-scripted-decoder scripted_decoder_main.cc)
target_link_libraries(mindstep-scripted-decoder PRIVATE mindstep_scripted_decoder_node mindstep_runtime
  mindstep_options)
