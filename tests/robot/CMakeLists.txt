# Tests of the robot model, its generator, kinematics, scenes and the third-party JVRC-1 URDF.
find_package(tinyxml2 REQUIRED)

mindstep_add_test(robot_model_test SOURCES robot_model_test.cc LIBS mindstep_robot GTest::gmock)
mindstep_add_test(robot_resource_path_test SOURCES resource_path_test.cc LIBS mindstep_robot GTest::gmock)
mindstep_add_test(robot_urdf_validation_test SOURCES urdf_validation_test.cc
  LIBS mindstep_robot spdlog::spdlog GTest::gmock)
mindstep_add_test(robot_kinematics_test SOURCES kinematics_test.cc LIBS mindstep_robot GTest::gmock)
mindstep_add_test(robot_collision_geometry_test SOURCES collision_geometry_test.cc
  LIBS mindstep_robot fcl GTest::gmock)
mindstep_add_test(robot_scene_test SOURCES scene_test.cc LIBS mindstep_robot fcl GTest::gmock)
mindstep_add_test(robot_jvrc1_test SOURCES jvrc1_test.cc LIBS mindstep_robot tinyxml2::tinyxml2)

if(NOT TARGET mindstep_urdfgen)
  return()
endif()
mindstep_add_test(robot_urdfgen_test SOURCES urdfgen_test.cc LIBS mindstep_urdfgen_core GTest::gmock)
add_dependencies(robot_urdfgen_test mindstep_urdfgen)
target_compile_definitions(robot_urdfgen_test PRIVATE
  MINDSTEP_URDFGEN_EXE="$<TARGET_FILE:mindstep_urdfgen>")
