# Input fuzzing: seeded mutations of EEG files and deploy/ configuration files through the public
# readers (see input_fuzz_test.cc). The regular build runs a bounded number of mutations; with
# -DMINDSTEP_SANITIZE_INPUTS=ON a second executable, input_fuzz_sanitized, is compiled with
# AddressSanitizer + UBSan from the reader sources alone (not the whole tree), so CI stays fast.
if(NOT TARGET mindstep_source OR NOT TARGET mindstep_decoder_node)
  message(STATUS "input fuzz test: needs the source and decoder/node components, skipped")
  return()
endif()

set(fuzz_sources input_fuzz_test.cc mutator.cc mutator.h)

# Loaders of the other processes, where this build has them (all of them in a full build).
set(fuzz_loader_libs "")
set(fuzz_loader_defs "")
foreach(pair "mindstep_scripted_decoder_node;SCRIPTED_DECODER" "mindstep_launcher;LAUNCHER"
             "mindstep_plant_node;PLANT" "mindstep_controller_node;CONTROLLER"
             "mindstep_planner_node;PLANNER")
  list(GET pair 0 lib)
  list(GET pair 1 def)
  if(TARGET ${lib})
    list(APPEND fuzz_loader_libs ${lib})
    list(APPEND fuzz_loader_defs MINDSTEP_FUZZ_${def})
  endif()
endforeach()

mindstep_add_test(input_fuzz_test
  SOURCES ${fuzz_sources}
  LIBS mindstep_source mindstep_decoder_node mindstep_eeg mindstep_common ${fuzz_loader_libs}
  TIMEOUT 300)
target_include_directories(input_fuzz_test PRIVATE "${PROJECT_SOURCE_DIR}/tests")
target_compile_definitions(input_fuzz_test PRIVATE ${fuzz_loader_defs})

if(NOT MINDSTEP_SANITIZE_INPUTS)
  return()
endif()

# The sanitized executable: the sources of the reader libraries compiled again with the
# sanitizers (libbiosig, yaml-cpp and the standard library stay uninstrumented).
set(sanitized_sources ${fuzz_sources}
  "${PROJECT_SOURCE_DIR}/tests/support/shared_data.cc"
  "${PROJECT_SOURCE_DIR}/tests/support/edf_writer.cc")
foreach(lib mindstep_common mindstep_eeg mindstep_source mindstep_decoder mindstep_decoder_node)
  get_target_property(lib_sources ${lib} SOURCES)
  get_target_property(lib_dir ${lib} SOURCE_DIR)
  foreach(s IN LISTS lib_sources)
    if(s MATCHES "\\.cc$")
      cmake_path(ABSOLUTE_PATH s BASE_DIRECTORY "${lib_dir}")
      list(APPEND sanitized_sources "${s}")
    endif()
  endforeach()
endforeach()
add_executable(input_fuzz_sanitized ${sanitized_sources})
target_include_directories(input_fuzz_sanitized PRIVATE "${PROJECT_SOURCE_DIR}/components"
                                                        "${PROJECT_SOURCE_DIR}/tests")
target_compile_definitions(input_fuzz_sanitized PRIVATE
  MINDSTEP_DEFAULT_SHARED_DIR="${MINDSTEP_SHARED_DIR}")
set(sanitize_flags -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g)
target_compile_options(input_fuzz_sanitized PRIVATE ${sanitize_flags})
target_link_options(input_fuzz_sanitized PRIVATE -fsanitize=address,undefined)
target_link_libraries(input_fuzz_sanitized PRIVATE Biosig::biosig yaml-cpp spdlog::spdlog Eigen3::Eigen
  GTest::gtest GTest::gtest_main mindstep_options)
# One CTest test for the whole executable (label "sanitize"): its findings are the sanitizer's
# reports, which abort the run.
add_test(NAME input_fuzz_sanitized COMMAND input_fuzz_sanitized)
set_tests_properties(input_fuzz_sanitized PROPERTIES
  LABELS sanitize TIMEOUT 900
  ENVIRONMENT "MINDSTEP_SOURCE_DIR=${PROJECT_SOURCE_DIR};ASAN_OPTIONS=detect_leaks=1:abort_on_error=1;UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")
