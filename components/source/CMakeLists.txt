# The signal source: DDS-free back-ends (synthetic subject, file replay) and the process that
# publishes their stream.
add_library(mindstep_source STATIC
  brain_session.cc brain_session.h
  eeg_backend.h
  file_backend.cc file_backend.h
  intent_schedule.cc intent_schedule.h
  recorded_user_session.cc recorded_user_session.h
  source_config.cc source_config.h
  synthetic_backend.cc synthetic_backend.h)
mindstep_expose_headers(mindstep_source source)
target_link_libraries(mindstep_source PUBLIC mindstep_eeg mindstep_common mindstep_options)

add_executable(mindstep-source source_main.cc source_node.cc source_node.h
  brain_source_node.cc brain_source_node.h eeg_publisher.cc eeg_publisher.h)
target_link_libraries(mindstep-source PRIVATE mindstep_source mindstep_runtime mindstep_options)
mindstep_unity_build(mindstep_source)
