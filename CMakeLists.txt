cmake_minimum_required(VERSION 3.25)
project(slamperf VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Benchmark SLAM algorithms for speed, accuracy, memory and energy per frame")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_C_STANDARD 11)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(SLAMPERF_WERROR "Treat warnings as errors in slamperf's own targets" ON)
option(SLAMPERF_BUILD_TESTS "Build the test suite" ON)
option(SLAMPERF_BUILD_BENCH "Build the benchmarks in bench/" ON)
option(SLAMPERF_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(SLAMPERF_BUILD_FUZZERS "Build libFuzzer targets (needs clang)" OFF)
set(SLAMPERF_SHARED_DATA "${CMAKE_CURRENT_SOURCE_DIR}/../shared/data" CACHE PATH
    "Real sample datasets used by tests (skipped when absent)")

execute_process(COMMAND git rev-parse --short=12 HEAD WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
                OUTPUT_VARIABLE SLAMPERF_GIT_HASH OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT SLAMPERF_GIT_HASH)
  set(SLAMPERF_GIT_HASH "unknown")
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(GNUInstallDirs)
include(SlamperfTargets)        # slamperf_target_defaults(), slamperf_add_test()
include(SlamperfDependencies)   # find_package() of everything, HAVE_* flags

# Plugins land next to each other so the runner finds them without installing.
set(SLAMPERF_PLUGIN_OUTPUT_DIR "${CMAKE_BINARY_DIR}/plugins")
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")

add_subdirectory(include)        # the SDK: C ABI + C++ helper (header only)
add_subdirectory(runner)         # the slamperf executable and its core libraries
foreach(dir power boards algorithms report)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt")
    add_subdirectory(${dir})
  endif()
endforeach()
if(SLAMPERF_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SLAMPERF_BUILD_BENCH AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt")
  add_subdirectory(bench)
endif()

include(SlamperfPackage)         # install rules, slamperfConfig.cmake, slamperf.pc
include(SlamperfBundle)          # what `slamperf deploy` bundles: target bundle-contents
