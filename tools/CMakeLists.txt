# climb guards itself on the components it needs, so a MINDSTEP_ONLY subset with the controller,
# plant and planner keeps the closed-loop tests that link it.
foreach(tool checks bench climb brain monitor operator render report urdfgen)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${tool}/CMakeLists.txt" AND
     (NOT MINDSTEP_ONLY OR tool STREQUAL "bench" OR tool STREQUAL "checks" OR tool STREQUAL "climb" OR tool STREQUAL "brain" OR tool STREQUAL "report" OR tool STREQUAL "operator" OR tool IN_LIST MINDSTEP_ONLY))
    add_subdirectory(${tool})
  endif()
endforeach()
