if(NOT TARGET mindstep_plant)
  return()
endif()

# Independent reference dynamics and shared fixtures of the plant tests.
add_library(mindstep_plant_test_support STATIC reference_dynamics.cc plant_fixtures.cc)
target_include_directories(mindstep_plant_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mindstep_plant_test_support PUBLIC mindstep_plant mindstep_test_support
                      PRIVATE mindstep_options)

mindstep_add_test(plant_simbody_robot_test SOURCES simbody_robot_test.cc
                  LIBS mindstep_plant_test_support TIMEOUT 120)
mindstep_add_test(plant_simulation_test SOURCES plant_simulation_test.cc
                  LIBS mindstep_plant_test_support TIMEOUT 300)
mindstep_add_test(plant_contact_model_test SOURCES contact_model_test.cc
                  LIBS mindstep_plant_test_support TIMEOUT 120)
mindstep_add_test(plant_external_push_test SOURCES external_push_test.cc
                  LIBS mindstep_plant_test_support GTest::gmock TIMEOUT 120)
if(TARGET mindstep_plant_node)
  mindstep_add_test(plant_node_config_test SOURCES plant_node_config_test.cc LIBS mindstep_plant_node)
endif()
