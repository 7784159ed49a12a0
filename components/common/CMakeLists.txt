# Shared, DDS-free utilities: strict YAML configuration, logging, clocks, running statistics.
add_library(mindstep_common STATIC config.cc config.h config_archive.cc config_archive.h exit_code.h logging.cc logging.h clock.h running_stats.h)
mindstep_expose_headers(mindstep_common common)
target_link_libraries(mindstep_common PUBLIC yaml-cpp Eigen3::Eigen spdlog::spdlog mindstep_options)
set_target_properties(mindstep_common PROPERTIES POSITION_INDEPENDENT_CODE ON)
