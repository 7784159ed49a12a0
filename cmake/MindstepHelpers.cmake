# mindstep_add_test(<name> SOURCES <files...> LIBS <targets...> [TIMEOUT s] [LABELS ...]
#                   [REALTIME <gtest filter>] [RUN_SERIAL])
# One GoogleTest executable registered with CTest; each TEST() becomes a CTest test.
# LABELS is the test tier (README, "Tests"): unit (the default: fast, deterministic, in process),
# closed_loop (in-process lockstep simulation of the controller and the plant, seconds to minutes),
# process (the components as processes over DDS, in lockstep or without timing claims), acceptance
# (slow checks on real data and full searches). REALTIME names the executable's wall-clock-paced
# tests (a gtest filter such as "*.RealTime*"): they get the label realtime and run serially,
# because a parallel test would starve them; the executable's other tests keep LABELS.
# RUN_SERIAL: CTest runs all of the executable's tests alone.
function(mindstep_add_test name)
  cmake_parse_arguments(ARG "RUN_SERIAL" "TIMEOUT;REALTIME" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} mindstep_test_support GTest::gtest GTest::gtest_main mindstep_options)
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  if(NOT ARG_LABELS)
    set(ARG_LABELS unit)
  endif()
  foreach(label IN LISTS ARG_LABELS)
    if(NOT label MATCHES "^(unit|closed_loop|process|acceptance)$")
      message(FATAL_ERROR "mindstep_add_test(${name}): label '${label}' is not one of unit, closed_loop, "
                          "process, acceptance (realtime comes from REALTIME)")
    endif()
  endforeach()
  set(props TIMEOUT ${ARG_TIMEOUT} ENVIRONMENT "MINDSTEP_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  set(tier_props ${props} LABELS "${ARG_LABELS}")
  if(ARG_RUN_SERIAL)
    list(APPEND tier_props RUN_SERIAL TRUE)
  endif()
  if(ARG_REALTIME)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_FILTER "-${ARG_REALTIME}" PROPERTIES ${tier_props})
    # One wall-clock test at a time (they share the lock), each beside at most one other test:
    # every realtime test holds with a CPU-bound process beside it (README, "Tests"), and they
    # no longer leave a core idle at the end of the suite.
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_FILTER "${ARG_REALTIME}"
                         PROPERTIES ${props} LABELS realtime RESOURCE_LOCK realtime)
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ${tier_props})
  endif()
endfunction()

# mindstep_add_benchmark(<name> SOURCES <files...> LIBS <targets...>)
function(mindstep_add_benchmark name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  if(NOT MINDSTEP_BUILD_BENCHMARKS)
    return()
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} benchmark::benchmark mindstep_options)
  target_include_directories(${name} PRIVATE "${PROJECT_SOURCE_DIR}/tools/bench")
endfunction()

# mindstep_expose_headers(<target> <folder>)
# The target's include path gets components/<folder> alone (through a link in the build tree,
# <build>/include/<folder>/<folder>), so that "#include "<folder>/x.h"" compiles only in targets
# that link the library, and an include of a component the target does not link fails to compile
# instead of linking by accident (tools/checks/check_layers.cmake checks the folder policy; this
# checks the link graph matches it).
function(mindstep_expose_headers target folder)
  set(root "${PROJECT_BINARY_DIR}/include/${folder}")
  if(NOT EXISTS "${root}/${folder}")
    file(MAKE_DIRECTORY "${root}")
    file(CREATE_LINK "${PROJECT_SOURCE_DIR}/components/${folder}" "${root}/${folder}" SYMBOLIC)
  endif()
  target_include_directories(${target} PUBLIC "${root}")
endfunction()

# Compiles a target of many small files in unity batches of 8: each file parses Eigen (and gtest
# in tests) anew, which dominated a clean build; batched, the target takes about a third of the
# CPU time (CI's 20-minute budget). Two files' anonymous-namespace names that clash then fail the
# build, as they should (rename one).
function(mindstep_unity_build target)
  set_target_properties(${target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
endfunction()
