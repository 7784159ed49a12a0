# Every C++ file of the project is formatted by its .clang-format (Google style, 100 columns).
#   cmake -DROOT=<project> -DCLANG_FORMAT=<clang-format 14> -P check_format.cmake
# Another clang-format major version formats some constructs differently, so the check needs the
# one Debian 12 ships (tools/install-deps.sh installs it) and skips, saying why, without it.
if(NOT CLANG_FORMAT OR NOT EXISTS "${CLANG_FORMAT}")
  message("SKIP: clang-format not found (apt-get install clang-format)")
  return()
endif()
execute_process(COMMAND ${CLANG_FORMAT} --version OUTPUT_VARIABLE version)
if(NOT version MATCHES "version 14\\.")
  message("SKIP: the format check needs clang-format 14 (Debian 12); found: ${version}")
  return()
endif()
file(GLOB_RECURSE files LIST_DIRECTORIES false
     ${ROOT}/components/*.h ${ROOT}/components/*.cc ${ROOT}/tests/*.h ${ROOT}/tests/*.cc
     ${ROOT}/tools/*.h ${ROOT}/tools/*.cc)
list(FILTER files EXCLUDE REGEX "/build[^/]*/")
list(LENGTH files count)
# One clang-format process for all files: starting one per file costs more than the formatting.
execute_process(COMMAND ${CLANG_FORMAT} --dry-run --Werror --style=file ${files}
                RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  # Each finding is "<file>:<line>:<column>: error: code should be clang-formatted".
  string(REGEX MATCHALL "[^\n]+:[0-9]+:[0-9]+: error" found "${err}")
  set(bad "")
  foreach(line ${found})
    string(REGEX REPLACE ":[0-9]+:[0-9]+: error$" "" f "${line}")
    file(RELATIVE_PATH rel ${ROOT} ${f})
    list(APPEND bad ${rel})
  endforeach()
  list(REMOVE_DUPLICATES bad)
  list(LENGTH bad n)
  list(JOIN bad "\n  " shown)
  message(FATAL_ERROR "${n} of ${count} files are not formatted; run clang-format -i on:\n  ${shown}")
endif()
message("${count} files formatted")
