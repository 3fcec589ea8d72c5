cmake_minimum_required(VERSION 3.25)
project(granref VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(GRANREF_BUILD_TESTS "Build the test suite" ON)
option(GRANREF_BUILD_BENCH "Build the Google Benchmark programs" ON)

# Floating point policy (docs/design.md): never -ffast-math anywhere; the
# library (both engines, the contact law, the integrator) is built with
# -ffp-contract=off so that no multiply-add is fused behind our back and the
# reference engine's arithmetic is exactly what its source says.
string(FIND "${CMAKE_CXX_FLAGS}" "fast-math" _fastmath)
if(NOT _fastmath EQUAL -1)
  message(FATAL_ERROR "granref must not be built with -ffast-math")
endif()

find_package(Threads REQUIRED)
find_package(OpenMP REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(GSL 2.7 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(fmt REQUIRED)

# The fuzz build (preset fuzz: clang, -fsanitize=fuzzer-no-link,address,undefined
# on everything): the library and the libFuzzer targets of tests/fuzz only.
option(GRANREF_FUZZ "build the libFuzzer targets of tests/fuzz (clang) instead of the tests and studies" OFF)

add_subdirectory(reference)
if(GRANREF_FUZZ)
  add_subdirectory(tests/fuzz)
  return()
endif()
add_subdirectory(validation)

if(GRANREF_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
