# Components as separate processes over DDS on loopback.
if(TARGET mindstep-source AND TARGET mindstep-decoder)
  mindstep_add_test(bmi_loopback_test SOURCES bmi_loopback_test.cc LIBS mindstep_runtime TIMEOUT 400)
  target_compile_definitions(bmi_loopback_test PRIVATE
    MINDSTEP_SOURCE_EXE="$<TARGET_FILE:mindstep-source>"
    MINDSTEP_DECODER_EXE="$<TARGET_FILE:mindstep-decoder>")
  add_dependencies(bmi_loopback_test mindstep-source mindstep-decoder)
endif()
