# Checks of the source tree itself, run as unit tests (layers in ../../tests/CMakeLists.txt).
add_executable(mindstep-function-length function_length.cc)
target_link_libraries(mindstep-function-length PRIVATE mindstep_options)

if(MINDSTEP_BUILD_TESTS)
  # No function in components/ over 120 lines, except those listed (with the reason) in
  # long_functions.txt; a listed function that got shorter must leave the list.
  add_test(NAME function_length_check
           COMMAND mindstep-function-length --max 120 --allow ${CMAKE_CURRENT_SOURCE_DIR}/long_functions.txt
                   ${PROJECT_SOURCE_DIR}/components)
  # The scanner itself, on a file written here: a 126-line function (braces in comments, strings,
  # raw strings and a lambda inside must not end it) and a 121-line inline method count; a constructor
  # with brace initializers, short functions, namespaces and structs do not.
  set(sample "${CMAKE_CURRENT_BINARY_DIR}/function_length_sample.cc")
  set(body "")
  foreach(i RANGE 1 118)
    string(APPEND body "  x += ${i};\n")
  endforeach()
  file(WRITE "${sample}"
    "namespace a {\nstruct S {\n  int v{0};\n  int inline_long() {\n${body}    return v;\n  }\n};\n"
    "int long_one(int x) {\n  // a brace in a comment }\n  const char* s = \"}\";\n"
    "  const char* r = R\"x(} { })x\";\n  auto f = [](int y) { return y; };\n  char c = '}';\n"
    "${body}  return x + f(1) + (s != r) + c;\n}\n"
    "A::A(int q) : m_{q}, n_(q) {\n  m_ += 1;\n}\n"
    "int short_one(int x) { return x; }\n}  // namespace a\n")
  add_test(NAME function_length_finds_long_functions
           COMMAND mindstep-function-length --max 120 --expect 2 "${sample}")
  set_tests_properties(function_length_check function_length_finds_long_functions PROPERTIES LABELS unit)

  # The tree is formatted (.clang-format); skipped without clang-format 14.
  find_program(MINDSTEP_CLANG_FORMAT NAMES clang-format-14 clang-format)
  add_test(NAME format_check
           COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -DCLANG_FORMAT=${MINDSTEP_CLANG_FORMAT}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_format.cmake)
  set_tests_properties(format_check PROPERTIES LABELS unit SKIP_REGULAR_EXPRESSION "SKIP: ")
endif()
