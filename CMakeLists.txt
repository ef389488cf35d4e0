cmake_minimum_required(VERSION 3.25)
project(hilbench VERSION 0.1.0 DESCRIPTION "Hardware-in-the-loop test bench" LANGUAGES CXX)

option(HIL_BUILD_TESTS "Build the test suite" ON)
option(HIL_BUILD_PERF "Build the benchmark programs in perf/" ON)
option(HIL_WERROR "Treat compiler warnings as errors" OFF)
# scripts/test.sh --sanitize builds with "address,undefined", --tsan with "thread". Every
# report is fatal (-fno-sanitize-recover) so that a finding fails the test that caused it.
set(HIL_SANITIZE "" CACHE STRING "Sanitizers to build with (address,undefined or thread); empty for none")
option(HIL_FUZZ "Build the libFuzzer targets in tests/fuzz (needs clang)" OFF)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

find_package(box2d 2.4.1 REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(CLI11 REQUIRED)

if(HIL_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "HIL_FUZZ needs clang (scripts/fuzz.sh configures it): libFuzzer is clang's")
  endif()
  # Coverage for libFuzzer in every library the targets link; the targets add -fsanitize=fuzzer.
  add_compile_options(-fsanitize=fuzzer-no-link)
  if(NOT HIL_SANITIZE)
    set(HIL_SANITIZE address,undefined)
  endif()
endif()
if(HIL_SANITIZE)
  # -g1: less compile time than -g, still line numbers in every report. -O2 as the plain build:
  # at -O1 Eigen's expression templates are not inlined, and the estimator oracles ran 100× slower.
  add_compile_options(-O2 -g1 -fsanitize=${HIL_SANITIZE} -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${HIL_SANITIZE})
endif()

include(cmake/HilModule.cmake)
# Code generated at build time from robot.dbc (hil_dbc generate), included by module path
# ("firmware/core/robot_messages.hpp") like the sources.
set(HIL_GENERATED_DIR ${PROJECT_BINARY_DIR}/generated)

add_subdirectory(common)
add_subdirectory(plant)
add_subdirectory(plant/sensors)
add_subdirectory(firmware_iface)
add_subdirectory(fault_injection)
add_subdirectory(firmware/core)
add_subdirectory(firmware/targets/link)
add_subdirectory(firmware/targets/host)
include(cmake/Stm32f4Target.cmake)
add_subdirectory(bench)

add_subdirectory(tools)
if(HIL_BUILD_PERF)
  find_package(benchmark REQUIRED)
  add_subdirectory(perf)
endif()
if(HIL_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
