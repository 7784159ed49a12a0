# The launcher: deployment files (DDS-free library) and the supervising process.
add_library(mindstep_launcher STATIC deployment.cc deployment.h process_supervisor.cc process_supervisor.h)
mindstep_expose_headers(mindstep_launcher launcher)
target_link_libraries(mindstep_launcher PUBLIC mindstep_common mindstep_options)

add_executable(mindstep-launcher launcher_main.cc)
target_link_libraries(mindstep-launcher PRIVATE mindstep_launcher mindstep_runtime mindstep_options)
