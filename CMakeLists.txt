cmake_minimum_required(VERSION 3.25)
project(mindstep VERSION 0.1.0 DESCRIPTION "Brain-controlled whole-body humanoid motion over DDS" LANGUAGES CXX)

# Release unless the user asks otherwise: the loops here are real-time and Debug is 10-50x slower.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(MINDSTEP_BUILD_TESTS "Build the test suite" ON)
option(MINDSTEP_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
# Adds input_fuzz_sanitized (tests/fuzz): the input readers rebuilt with ASan + UBSan and fuzzed.
option(MINDSTEP_SANITIZE_INPUTS "Build the input fuzz test under AddressSanitizer + UBSan" OFF)
# Developers working on a few components can restrict the build to them, e.g.
# -DMINDSTEP_ONLY="common;runtime;idl" (empty: everything).
set(MINDSTEP_ONLY "" CACHE STRING "Build only these components (and their tests); empty = all")

list(APPEND CMAKE_MODULE_PATH "${PROJECT_SOURCE_DIR}/cmake")

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(fastcdr REQUIRED)
find_package(fastrtps 2.9 REQUIRED)
find_package(Simbody REQUIRED)
find_package(urdfdom REQUIRED)
find_package(fcl REQUIRED)
find_package(Ceres REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(spdlog REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Biosig REQUIRED)
find_program(FASTDDSGEN fastddsgen REQUIRED)

# Project-wide language level and warnings, attached per target (no global flags).
add_library(mindstep_options INTERFACE)
target_compile_features(mindstep_options INTERFACE cxx_std_20)
target_compile_options(mindstep_options INTERFACE -Wall -Wextra -Wpedantic)

# Where tests look for the read-only shared material (real EEG, third-party models). Tests skip
# with a message when it is absent; MINDSTEP_SHARED_DIR in the environment overrides it.
set(MINDSTEP_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH "Shared data folder used by tests")

if(MINDSTEP_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()
if(MINDSTEP_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()

include(MindstepHelpers)

# All component executables side by side, so the launcher finds them next to itself.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/bin")

add_subdirectory(idl)
add_subdirectory(components)
add_subdirectory(tools)
if(MINDSTEP_BUILD_TESTS)
  add_subdirectory(tests)
endif()
