# Robot model and world: URDF + contact surfaces + scenes, and Simbody-free forward kinematics.
find_package(tinyxml2 REQUIRED)  # urdfdom's own XML parser; URDF document order, raw-value checks

add_library(mindstep_robot STATIC
  contact_surface.cc
  resource_path.cc
  urdf_validation.cc
  xml_line.cc xml_line.h
  robot_model.cc
  kinematics.cc
  collision_geometry.cc
  fcl_geometry.cc fcl_geometry.h
  scene.cc)
mindstep_expose_headers(mindstep_robot robot)
target_include_directories(mindstep_robot SYSTEM PUBLIC ${urdfdom_INCLUDE_DIRS})
target_link_libraries(mindstep_robot
  PUBLIC mindstep_common Eigen3::Eigen yaml-cpp ${urdfdom_LIBRARIES} fcl
  PRIVATE tinyxml2::tinyxml2 spdlog::spdlog mindstep_options)
set_target_properties(mindstep_robot PROPERTIES POSITION_INDEPENDENT_CODE ON)
mindstep_unity_build(mindstep_robot)
