# The plugin SDK: headers compile alone as C11 and C++20 with strict warnings, and an
# out-of-tree plugin builds against the installed tree alone (find_package and pkg-config).
add_library(sdk_header_compile_c OBJECT header_compile.c)
target_link_libraries(sdk_header_compile_c PRIVATE slamperf::sdk)
set_target_properties(sdk_header_compile_c PROPERTIES C_STANDARD 11 C_EXTENSIONS OFF)
target_compile_options(sdk_header_compile_c PRIVATE -Wall -Wextra -Wpedantic -Werror)
add_library(sdk_header_compile_cxx OBJECT header_compile.cpp)
target_link_libraries(sdk_header_compile_cxx PRIVATE slamperf::sdk)
target_compile_options(sdk_header_compile_cxx PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Werror)

slamperf_add_test(test_sdk SOURCES test_abi.cpp LIBS slamperf::sdk)
target_sources(test_sdk PRIVATE $<TARGET_OBJECTS:sdk_header_compile_c> $<TARGET_OBJECTS:sdk_header_compile_cxx>)

if(NOT CMAKE_CROSSCOMPILING)
  # Installs this build into a temporary prefix and builds tests/sdk/out_of_tree against it.
  slamperf_add_test(test_sdk_out_of_tree SOURCES test_out_of_tree.cpp TIMEOUT 600)
  target_compile_definitions(test_sdk_out_of_tree PRIVATE
    SLAMPERF_CMAKE_COMMAND="${CMAKE_COMMAND}"
    SLAMPERF_OUT_OF_TREE_SOURCE="${CMAKE_CURRENT_SOURCE_DIR}/out_of_tree")
  add_dependencies(test_sdk_out_of_tree slamperf)
endif()
