# Unit, integration and end-to-end tests, one folder per feature (GoogleTest + CTest).
# Tests that need ../shared/data skip with a clear message when it is absent.
add_library(slamperf_test_support STATIC support/test_support.cpp support/test_main.cpp)
target_include_directories(slamperf_test_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(slamperf_test_support PUBLIC GTest::gtest slamperf::common)
target_compile_definitions(slamperf_test_support PRIVATE
  SLAMPERF_DEFAULT_SHARED_DATA="${SLAMPERF_SHARED_DATA}"
  SLAMPERF_DEFAULT_BINARY_DIR="${CMAKE_BINARY_DIR}"
  SLAMPERF_DEFAULT_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  SLAMPERF_DEFAULT_PLUGIN_PATH="${SLAMPERF_PLUGIN_OUTPUT_DIR}")
# Cross builds: the `slamperf` executable that tests start runs under the same qemu-user
# wrapper as the tests themselves (works without binfmt_misc).
if(CMAKE_CROSSCOMPILING_EMULATOR)
  list(JOIN CMAKE_CROSSCOMPILING_EMULATOR "' '" slamperf_test_emulator)
  target_compile_definitions(slamperf_test_support PRIVATE
    SLAMPERF_DEFAULT_EMULATOR="'${slamperf_test_emulator}' ")
endif()
slamperf_target_defaults(slamperf_test_support)

slamperf_add_test(test_cli SOURCES cli/test_cli.cpp cli/test_command_model.cpp cli/test_command_registry.cpp
                  LIBS slamperf_cli)
add_dependencies(test_cli slamperf)

file(GLOB feature_dirs LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir IN LISTS feature_dirs)
  if(NOT dir STREQUAL "cli" AND NOT dir STREQUAL "support"
     AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt")
    add_subdirectory(${dir})
  endif()
endforeach()
