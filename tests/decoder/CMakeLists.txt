# Decoder unit tests (one file per concept) and acceptance tests on real and synthetic EEG.
if(NOT TARGET mindstep_decoder)
  return()
endif()

mindstep_add_test(decoder_unit_tests
  SOURCES
    bandpass_filter_test.cc
    resampler_test.cc
    preprocessor_test.cc
    stop_check_test.cc
    spatial_filter_test.cc
    covariance_recursion_test.cc
    logistic_output_test.cc
    hysteresis_test.cc
    symmetric_features_test.cc
    covariance_dataset_test.cc
    trainer_test.cc
    evaluation_test.cc
    decoder_model_test.cc
    spd_math_test.cc
    trial_classifier_test.cc
    online_models_test.cc
    trial_trainer_test.cc
    rest_centring_test.cc
  LIBS mindstep_decoder
  TIMEOUT 120)
mindstep_unity_build(decoder_unit_tests)

# The real-EEG user (RecordedTrialEeg on S002, skipped without ../shared) through the online
# decoder.
mindstep_add_test(decoder_recorded_trial_online_test
  SOURCES recorded_trial_online_test.cc
  LIBS mindstep_decoder
  TIMEOUT 120)

# Separate binary: it replaces global operator new to count allocations.
mindstep_add_test(decoder_online_tests
  SOURCES online_decoder_test.cc
  LIBS mindstep_decoder
  TIMEOUT 120)

mindstep_add_test(decoder_real_eeg_tests
  SOURCES real_eeg_acceptance_test.cc
  LIBS mindstep_decoder
  TIMEOUT 120
  LABELS acceptance)

# The MOABB within-session protocol on S001-S006 (issue 19); minutes, not seconds.
mindstep_add_test(decoder_moabb_tests
  SOURCES moabb_acceptance_test.cc
  LIBS mindstep_decoder
  TIMEOUT 1800
  LABELS acceptance)

if(EXISTS "${PROJECT_SOURCE_DIR}/components/eeg/synthetic_eeg.cc")
  mindstep_add_test(decoder_synthetic_tests
    SOURCES synthetic_acceptance_test.cc
    LIBS mindstep_decoder
    TIMEOUT 120
    LABELS acceptance)
endif()
# decoder.clock stream with the source and decoder processes over DDS (label process).
if(TARGET mindstep-decoder AND TARGET mindstep-source)
  mindstep_add_test(decoder_stream_clock_test SOURCES decoder_stream_clock_test.cc
    LIBS mindstep_runtime yaml-cpp TIMEOUT 300 LABELS process)
  target_compile_definitions(decoder_stream_clock_test PRIVATE
    MINDSTEP_SOURCE_EXE="$<TARGET_FILE:mindstep-source>"
    MINDSTEP_DECODER_EXE="$<TARGET_FILE:mindstep-decoder>")
  add_dependencies(decoder_stream_clock_test mindstep-source mindstep-decoder)
endif()
if(TARGET mindstep_decoder_node)
  mindstep_add_test(decoder_config_test SOURCES decoder_config_test.cc LIBS mindstep_decoder_node)
  mindstep_add_test(decoder_node_parts_test SOURCES decoder_node_parts_test.cc LIBS mindstep_decoder_node
    TIMEOUT 120)
endif()
