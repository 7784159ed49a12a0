# Runs one command and checks its exit code and that its output names what was wrong.
#   cmake -DEXPECT=<code> -DMATCH=<regex or empty> -DCOMMAND="<exe>;<arg>;..." -P check_exit_code.cmake
# The exit codes are those of components/common/exit_code.h, which every mindstep program uses.
if(NOT DEFINED EXPECT OR NOT DEFINED COMMAND)
  message(FATAL_ERROR "check_exit_code.cmake needs -DEXPECT=<code> and -DCOMMAND=<list>")
endif()
execute_process(COMMAND ${COMMAND} RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err
                TIMEOUT 60)
string(REPLACE ";" " " shown "${COMMAND}")
if(NOT "${code}" STREQUAL "${EXPECT}")
  message(FATAL_ERROR "'${shown}' exited with ${code}, expected ${EXPECT}\nstdout:\n${out}\nstderr:\n${err}")
endif()
if(DEFINED MATCH AND NOT MATCH STREQUAL "" AND NOT "${out}${err}" MATCHES "${MATCH}")
  message(FATAL_ERROR "'${shown}' exited with ${code} as expected, but its output does not match "
                      "'${MATCH}'\nstdout:\n${out}\nstderr:\n${err}")
endif()
