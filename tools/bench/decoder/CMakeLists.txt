# Decoder benchmarks (Release): preprocessing per 2048-Hz sample, one 128-Hz classification step,
# training on 15 min of 64-channel calibration; and the cross-validation sweep used to pick the
# defaults (prints tables, not a benchmark).
if(NOT TARGET mindstep_decoder)
  return()
endif()
mindstep_add_benchmark(decoder_bench
  SOURCES decoder_bench.cc
  LIBS mindstep_decoder)
if(TARGET decoder_bench)
  target_compile_definitions(decoder_bench PRIVATE
    MINDSTEP_DEFAULT_SHARED_DIR="${MINDSTEP_SHARED_DIR}")
endif()
mindstep_add_benchmark(decoder_models_bench
  SOURCES decoder_models_bench.cc
  LIBS mindstep_decoder)
add_executable(decoder_cv_sweep cv_sweep.cc)
target_link_libraries(decoder_cv_sweep PRIVATE mindstep_decoder mindstep_options)
target_compile_definitions(decoder_cv_sweep PRIVATE MINDSTEP_DEFAULT_SHARED_DIR="${MINDSTEP_SHARED_DIR}")
