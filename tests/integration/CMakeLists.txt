# Components as separate processes over DDS on loopback.
if(TARGET mindstep-source AND TARGET mindstep-decoder)
  mindstep_add_test(bmi_loopback_test SOURCES bmi_loopback_test.cc LIBS mindstep_runtime TIMEOUT 400 REALTIME "*")
  target_compile_definitions(bmi_loopback_test PRIVATE
    MINDSTEP_SOURCE_EXE="$<TARGET_FILE:mindstep-source>"
    MINDSTEP_DECODER_EXE="$<TARGET_FILE:mindstep-decoder>")
  add_dependencies(bmi_loopback_test mindstep-source mindstep-decoder)
endif()

if(TARGET mindstep-plant AND TARGET mindstep-hold)
  # Serial: its real-time run must not share the two cores with another process-heavy test (it
  # fell once beside the BMI loopback test).
  mindstep_add_test(plant_loopback_test SOURCES plant_loopback_test.cc TIMEOUT 200 LABELS process
    REALTIME "*.RealTime*")
  target_compile_definitions(plant_loopback_test PRIVATE
    MINDSTEP_PLANT_EXE="$<TARGET_FILE:mindstep-plant>"
    MINDSTEP_HOLD_EXE="$<TARGET_FILE:mindstep-hold>")
  add_dependencies(plant_loopback_test mindstep-plant mindstep-hold)
endif()

if(TARGET mindstep-source)
  mindstep_add_test(source_cli_test SOURCES source_cli_test.cc TIMEOUT 60)
  target_compile_definitions(source_cli_test PRIVATE MINDSTEP_SOURCE_EXE="$<TARGET_FILE:mindstep-source>")
  add_dependencies(source_cli_test mindstep-source)
endif()

if(TARGET mindstep-decoder)
  mindstep_add_test(decoder_cli_test SOURCES decoder_cli_test.cc LIBS mindstep_decoder TIMEOUT 120 LABELS process)
  target_compile_definitions(decoder_cli_test PRIVATE MINDSTEP_DECODER_EXE="$<TARGET_FILE:mindstep-decoder>")
  add_dependencies(decoder_cli_test mindstep-decoder)
endif()

if(TARGET mindstep-plant AND TARGET mindstep-controller)
  # Two lockstep climbs (~10 s wall each), a real-time climb (~15 s) and a real-time stand
  # (~21 s), alone on the machine: the real-time plant and controller need a core each.
  mindstep_add_test(stair_climb_loopback_test SOURCES stair_climb_loopback_test.cc TIMEOUT 400
    LABELS process REALTIME "*.RealTime*")
  target_compile_definitions(stair_climb_loopback_test PRIVATE
    MINDSTEP_PLANT_EXE="$<TARGET_FILE:mindstep-plant>"
    MINDSTEP_CONTROLLER_EXE="$<TARGET_FILE:mindstep-controller>")
  add_dependencies(stair_climb_loopback_test mindstep-plant mindstep-controller)
endif()

if(TARGET mindstep-plant AND TARGET mindstep-controller AND TARGET mindstep-scripted-decoder)
  # Figure 9 over DDS in lockstep: a stall without commands (~12 s simulated), then the climb
  # with the scripted decoder's "up" commands (~16 s simulated); the commanded climb again in
  # real time (~19 s wall). Serial, like the stair climb.
  mindstep_add_test(figure9_loopback_test SOURCES figure9_loopback_test.cc TIMEOUT 300
    LABELS process REALTIME "*.RealTime*")
  target_compile_definitions(figure9_loopback_test PRIVATE
    MINDSTEP_PLANT_EXE="$<TARGET_FILE:mindstep-plant>"
    MINDSTEP_CONTROLLER_EXE="$<TARGET_FILE:mindstep-controller>"
    MINDSTEP_SCRIPTED_DECODER_EXE="$<TARGET_FILE:mindstep-scripted-decoder>")
  add_dependencies(figure9_loopback_test mindstep-plant mindstep-controller mindstep-scripted-decoder)
endif()

if(TARGET mindstep_brain)
  # The brain in the loop in one process, lockstep (tools/brain): Figure 6 through the decoder,
  # Figure 9 with and without the user's "up", repeatability (~70 s of CPU in Release).
  mindstep_add_test(brain_closed_loop_test SOURCES brain_closed_loop_test.cc
    LIBS mindstep_brain TIMEOUT 600 LABELS closed_loop)
endif()

if(TARGET mindstep_brain)
  # The real-EEG user (eegmmidb S001-S006, ../shared) on Figure 9 in one process: the subjects
  # with calibration CV AUC >= 0.75 climb (the others only calibrate); two runs at a time, ~2 min.
  mindstep_add_test(brain_real_eeg_test SOURCES brain_real_eeg_test.cc
    LIBS mindstep_brain TIMEOUT 900 LABELS acceptance)
endif()

if(TARGET mindstep-plant AND TARGET mindstep-controller AND TARGET mindstep-decoder AND
   TARGET mindstep-source)
  # Figure 9 with a brain over DDS, four processes in lockstep, twice (bit-identical): ~1 min.
  mindstep_add_test(brain_loopback_test SOURCES brain_loopback_test.cc TIMEOUT 400 LABELS process)
  target_compile_definitions(brain_loopback_test PRIVATE
    MINDSTEP_PLANT_EXE="$<TARGET_FILE:mindstep-plant>"
    MINDSTEP_CONTROLLER_EXE="$<TARGET_FILE:mindstep-controller>"
    MINDSTEP_DECODER_EXE="$<TARGET_FILE:mindstep-decoder>"
    MINDSTEP_SOURCE_EXE="$<TARGET_FILE:mindstep-source>")
  add_dependencies(brain_loopback_test mindstep-plant mindstep-controller mindstep-decoder
    mindstep-source)
endif()
