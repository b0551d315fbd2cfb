cmake_minimum_required(VERSION 3.22)
project(vinesim VERSION 0.1.0 LANGUAGES CXX)

# Layered libraries (each a directory), one executable. The layering is the
# design's contract: controller/ sees only the standard library and Eigen,
# model/ sees no Bullet, YAML or GL, sim/ alone sees Bullet, and yaml-cpp is
# included by one file in scenes/.

option(VINESIM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(VINESIM_TSAN "Build with ThreadSanitizer (not together with VINESIM_SANITIZE)" OFF)
option(VINESIM_FUZZ "Also build the libFuzzer harnesses of tests/fuzz (clang only; scripts/fuzz.sh)" OFF)
option(VINESIM_BUILD_TESTS "Build the test suite" ON)
option(VINESIM_BUILD_BENCH "Build the benchmarks in bench/" ON)
option(VINESIM_BUILD_PYTHON "Build the Python module (build/python/vinesim)" ON)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
# The Python module links the same static libraries as the CLI, so they are
# built position-independent (cmake/VinesimOptions.cmake keeps calls direct).
if(VINESIM_BUILD_PYTHON)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()

include(cmake/VinesimOptions.cmake)
include(cmake/Dependencies.cmake)

add_subdirectory(controller)
add_subdirectory(model)
add_subdirectory(scenes)
add_subdirectory(sim)
if(VINESIM_BUILD_PYTHON)
  add_subdirectory(python)
endif()

if(VINESIM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(VINESIM_BUILD_BENCH)
  add_subdirectory(bench)
endif()
