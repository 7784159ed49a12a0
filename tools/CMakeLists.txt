foreach(tool checks bench monitor render urdfgen)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${tool}/CMakeLists.txt" AND
     (NOT MINDSTEP_ONLY OR tool STREQUAL "bench" OR tool STREQUAL "checks" OR tool IN_LIST MINDSTEP_ONLY))
    add_subdirectory(${tool})
  endif()
endforeach()
