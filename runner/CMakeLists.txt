# The slamperf executable and its core libraries. Each feature folder builds one static
# library (slamperf_<folder>) and adds its sub-command source to the `slamperf` executable.
configure_file(common/build_info.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/slamperf/build_info.h @ONLY)

add_library(slamperf_common STATIC
  common/error.cpp
  common/build_info.cpp
  common/bulk_heap.cpp
  common/checked_file.cpp
  common/output_dir.cpp
  common/output_guard.cpp
  common/printable.cpp
  common/runtime_module.cpp)
add_library(slamperf::common ALIAS slamperf_common)
target_include_directories(slamperf_common PUBLIC
  ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(slamperf_common PUBLIC slamperf::sdk Threads::Threads PRIVATE ${CMAKE_DL_LIBS})
target_compile_definitions(slamperf_common PRIVATE SLAMPERF_INSTALL_LIBDIR="${CMAKE_INSTALL_LIBDIR}")
slamperf_target_defaults(slamperf_common)

# The command model every command is declared with: parsing, help, usage errors.
add_library(slamperf_cli STATIC cli/command_registry.cpp cli/invocation.cpp cli/option_errors.cpp)
target_link_libraries(slamperf_cli PUBLIC slamperf::common Boost::program_options)
slamperf_target_defaults(slamperf_cli)

add_executable(slamperf cli/main.cpp cli/cmd_version.cpp)
target_link_libraries(slamperf PRIVATE slamperf::common slamperf_cli Boost::program_options)
slamperf_target_defaults(slamperf)
set_target_properties(slamperf PROPERTIES ENABLE_EXPORTS ON)
install(TARGETS slamperf RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# Feature folders, in dependency order. A folder is built when it has a CMakeLists.txt.
foreach(feature cloud dataset trajectory metrics convert generate summary run deploy sweep explore)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${feature}/CMakeLists.txt")
    add_subdirectory(${feature})
  endif()
endforeach()
slamperf_lean_executable(slamperf)  # cmake/SlamperfStaticDeps.cmake
