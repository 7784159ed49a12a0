if(NOT TARGET mindstep_plant OR NOT TARGET mindstep_qp OR NOT TARGET mindstep_controller)
  return()
endif()
mindstep_add_benchmark(whole_body_qp_benchmark SOURCES whole_body_qp_benchmark.cc
  LIBS mindstep_controller mindstep_plant)
if(TARGET whole_body_qp_benchmark)
  target_compile_definitions(whole_body_qp_benchmark PRIVATE
    MINDSTEP_CONTROLLER_BENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
mindstep_add_benchmark(whole_body_controller_benchmark SOURCES whole_body_controller_benchmark.cc
  LIBS mindstep_controller mindstep_plant)
if(TARGET whole_body_controller_benchmark)
  target_compile_definitions(whole_body_controller_benchmark PRIVATE
    MINDSTEP_CONTROLLER_BENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
