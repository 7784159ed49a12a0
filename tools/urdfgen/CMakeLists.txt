# URDF generator for the project's HRP-2-class robot (models/hrp2/hrp2_params.yaml -> hrp2.urdf).
# It reuses the strict YAML reader (common/config.h, through the robot library); skipped when that
# library is not configured (MINDSTEP_ONLY without "robot").
if(NOT TARGET mindstep_robot)
  return()
endif()
add_library(mindstep_urdfgen_core STATIC urdf_generator.cc)
target_include_directories(mindstep_urdfgen_core PUBLIC ${PROJECT_SOURCE_DIR}/tools)
target_link_libraries(mindstep_urdfgen_core PUBLIC mindstep_robot PRIVATE mindstep_options)

add_executable(mindstep_urdfgen main.cc)
target_link_libraries(mindstep_urdfgen PRIVATE mindstep_urdfgen_core CLI11::CLI11 mindstep_options)
