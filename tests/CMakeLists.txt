# Helpers shared by all tests (locating ../shared, skipping with a message when it is absent).
add_library(mindstep_test_support STATIC support/shared_data.cc support/shared_data.h
  support/child_process.cc support/child_process.h support/edf_writer.cc support/edf_writer.h
  support/summary_file.cc support/summary_file.h)
target_include_directories(mindstep_test_support PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_definitions(mindstep_test_support PRIVATE MINDSTEP_DEFAULT_SHARED_DIR="${MINDSTEP_SHARED_DIR}")
target_link_libraries(mindstep_test_support PUBLIC GTest::gtest mindstep_options)

# Linked only by the tests of "no allocation" contracts: it replaces malloc and friends.
add_library(mindstep_allocation_counter OBJECT support/allocation_counter.cc support/allocation_counter.h)
target_include_directories(mindstep_allocation_counter PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(mindstep_allocation_counter PRIVATE mindstep_options)

foreach(component idl common runtime eeg decoder source qp robot plan dynamics plant controller planner launcher
                  scripted_decoder integration fuzz exit_codes)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${component}/CMakeLists.txt" AND
     (NOT MINDSTEP_ONLY OR component IN_LIST MINDSTEP_ONLY))
    add_subdirectory(${component})
  endif()
endforeach()

# The layers of DESIGN.md: no component includes another (tools/checks/check_layers.cmake), and the
# check itself finds a planner that includes the controller (a tree written here for the purpose).
add_test(NAME layers_check COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR}
         -P ${PROJECT_SOURCE_DIR}/tools/checks/check_layers.cmake)
set(bad_tree "${CMAKE_CURRENT_BINARY_DIR}/layers_check_bad_tree")
file(WRITE "${bad_tree}/components/planner/uses_controller.cc" "#include \"controller/fsm.h\"\n")
file(WRITE "${bad_tree}/components/planner/uses_plan.cc" "#include \"plan/contact_plan.h\"\n")
file(WRITE "${bad_tree}/components/newfolder/unplaced.cc" "int unplaced = 0;\n")
# Two violations: the controller include and the folder with no place (the plan include is allowed).
add_test(NAME layers_check_finds_violations COMMAND ${CMAKE_COMMAND} -DROOT=${bad_tree} -DEXPECT_VIOLATIONS=2
         -P ${PROJECT_SOURCE_DIR}/tools/checks/check_layers.cmake)
set_tests_properties(layers_check layers_check_finds_violations PROPERTIES LABELS unit)
