# Motor-imagery decoder core (paper §4): preprocessing, covariance recursion, logistic output,
# hysteresis, spectral-l1 logistic regression training, model files and cross-validated evaluation.
# Free of DDS; the decoder node maps IDL samples onto OnlineDecoder.
if(NOT TARGET mindstep_eeg)
  message(STATUS "mindstep_decoder: mindstep_eeg not defined yet, decoder library skipped")
  return()
endif()

add_library(mindstep_decoder
  stop_check.cc
  bandpass_filter.cc
  resampler.cc
  spatial_filter.cc
  preprocessor.cc
  covariance_recursion.cc
  logistic_output.cc
  hysteresis.cc
  symmetric_features.cc
  decoder_model.cc
  online_decoder.cc
  calibration_trials.cc
  covariance_dataset.cc
  trainer.cc
  evaluation.cc
  spd_math.cc
  l2_logistic.cc
  trial_classifier.cc
  tangent_space_lr.cc
  csp_lda.cc
  mdm.cc
  spectral_lr.cc
  model_selection.cc
  trial_epochs.cc
  decoder_registry.cc
  moabb_evaluation.cc
  filtered_log_variance.cc
  trial_trainer.cc
  rest_centring.cc
)
mindstep_expose_headers(mindstep_decoder decoder)
target_link_libraries(mindstep_decoder
  PUBLIC mindstep_eeg Eigen3::Eigen mindstep_options
  PRIVATE yaml-cpp)
mindstep_unity_build(mindstep_decoder)
