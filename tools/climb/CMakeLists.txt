# The in-process closed loop (controller + plant, lockstep, emulated real-time misses) as a library
# for the closed-loop tests, and mindstep-climb, which runs every scene's plan through it.
if(NOT (TARGET mindstep_controller AND TARGET mindstep_plant))
  return()
endif()

add_library(mindstep_climb STATIC closed_loop.cc realtime_disturbance.cc climb_run.cc)
target_include_directories(mindstep_climb PUBLIC ${PROJECT_SOURCE_DIR}/tools)
target_link_libraries(mindstep_climb PUBLIC mindstep_controller mindstep_plant
  PRIVATE mindstep_options)

if(NOT TARGET mindstep_planner)
  return()
endif()
find_package(Threads REQUIRED)
add_executable(mindstep-climb main.cc)
target_link_libraries(mindstep-climb PRIVATE mindstep_climb mindstep_planner CLI11::CLI11
  Threads::Threads mindstep_options)
