# The scripted decoder: its command script and configuration (DDS-free), and the process over DDS.
if(NOT TARGET mindstep_scripted_decoder_node)
  return()
endif()

mindstep_add_test(scripted_decoder_unit_tests
  SOURCES command_script_test.cc scripted_decoder_config_test.cc
  LIBS mindstep_scripted_decoder_node
  TIMEOUT 60)

if(TARGET mindstep-scripted-decoder)
  mindstep_add_test(scripted_decoder_process_test SOURCES scripted_decoder_process_test.cc
    LIBS mindstep_runtime TIMEOUT 120 LABELS process)
  target_compile_definitions(scripted_decoder_process_test PRIVATE
    MINDSTEP_SCRIPTED_DECODER_EXE="$<TARGET_FILE:mindstep-scripted-decoder>")
  add_dependencies(scripted_decoder_process_test mindstep-scripted-decoder)
endif()
