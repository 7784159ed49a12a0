# Time per posture-generator call for the contact states of the planner tests, and planning time
# of whole contact plans (stair, three stairs, handrail step, handrail high step).
if(NOT TARGET mindstep_planner)
  return()
endif()
mindstep_add_benchmark(planner_posture_generator_bench SOURCES posture_generator_bench.cc
  LIBS mindstep_planner)
if(TARGET planner_posture_generator_bench)
  target_compile_definitions(planner_posture_generator_bench PRIVATE
    MINDSTEP_PLANNER_BENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

mindstep_add_benchmark(planner_contact_planner_bench SOURCES contact_planner_bench.cc
  LIBS mindstep_planner)
if(TARGET planner_contact_planner_bench)
  target_compile_definitions(planner_contact_planner_bench PRIVATE
    MINDSTEP_PLANNER_BENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
