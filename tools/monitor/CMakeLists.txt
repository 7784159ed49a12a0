add_executable(mindstep-bmi-monitor bmi_monitor.cc)
target_link_libraries(mindstep-bmi-monitor PRIVATE mindstep_runtime mindstep_options)
