# The in-process brain-in-the-loop run (simulated user, synthetic EEG, online decoder, controller,
# plant; lockstep) as a library for the brain closed-loop tests, and mindstep-brain, which runs
# it over user seeds and profiles.
if(NOT (TARGET mindstep_climb AND TARGET mindstep_decoder AND TARGET mindstep_source))
  return()
endif()

add_library(mindstep_brain STATIC brain_run.cc)
target_include_directories(mindstep_brain PUBLIC ${PROJECT_SOURCE_DIR}/tools)
target_link_libraries(mindstep_brain PUBLIC mindstep_climb mindstep_decoder mindstep_source
  PRIVATE mindstep_options)

find_package(Threads REQUIRED)
add_executable(mindstep-brain main.cc)
target_link_libraries(mindstep-brain PRIVATE mindstep_brain CLI11::CLI11 Threads::Threads
  mindstep_options)
