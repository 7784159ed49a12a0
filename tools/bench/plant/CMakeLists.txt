if(NOT TARGET mindstep_plant)
  return()
endif()
mindstep_add_benchmark(plant_step_benchmark SOURCES plant_step_benchmark.cc LIBS mindstep_plant)
if(TARGET plant_step_benchmark)  # not made with -DMINDSTEP_BUILD_BENCHMARKS=OFF
  target_compile_definitions(plant_step_benchmark PRIVATE
    MINDSTEP_PLANT_BENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
