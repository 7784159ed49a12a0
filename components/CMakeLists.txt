# One folder per component; each builds its algorithm core as a library free of DDS and, where it
# is a process, a thin node executable on top of the runtime library.
foreach(component common runtime eeg decoder source qp robot plan dynamics plant controller planner launcher
                  decoder/node plant/node controller/node planner/node
                  scripted_decoder scripted_decoder/node)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${component}/CMakeLists.txt" AND
     (NOT MINDSTEP_ONLY OR component IN_LIST MINDSTEP_ONLY))
    add_subdirectory(${component})
  endif()
endforeach()
