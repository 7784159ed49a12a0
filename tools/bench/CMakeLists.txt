# Google Benchmark programs, one folder per component (Release builds only give meaningful figures).
foreach(component decoder eeg qp plant controller planner runtime)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${component}/CMakeLists.txt" AND
     (NOT MINDSTEP_ONLY OR component IN_LIST MINDSTEP_ONLY))
    add_subdirectory(${component})
  endif()
endforeach()
