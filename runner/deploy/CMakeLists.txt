# slamperf_deploy: boards over ssh — `slamperf sysroot pull`, `slamperf deploy` (relocatable
# bundles) and `slamperf remote` (runs on the board, results pulled back). docs/deploy.md.
find_program(SLAMPERF_PATCHELF patchelf)
if(NOT SLAMPERF_PATCHELF)
  message(STATUS "slamperf: patchelf not found; `slamperf deploy` needs it at run time (apt-get install patchelf)")
endif()

add_library(slamperf_deploy STATIC
  remote_target.cpp
  process.cpp
  remote_shell.cpp
  sysroot_pull.cpp
  elf_info.cpp
  debug_split.cpp
  bundle_assembler.cpp
  board_deploy.cpp
  stamped_memo.cpp
  board_dataset_cache.cpp
  remote_run_args.cpp
  remote_run.cpp)
add_library(slamperf::deploy ALIAS slamperf_deploy)
target_include_directories(slamperf_deploy PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(slamperf_deploy PUBLIC slamperf::common slamperf::run nlohmann_json::nlohmann_json)
slamperf_target_defaults(slamperf_deploy)

target_sources(slamperf PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/cmd_sysroot.cpp ${CMAKE_CURRENT_SOURCE_DIR}/cmd_remote.cpp)
target_link_libraries(slamperf PRIVATE slamperf_deploy Boost::program_options)
# deploy needs the board profiles (boards/, defined later: resolved at generate time).
target_sources(slamperf PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/cmd_deploy.cpp)
set_source_files_properties(cmd_deploy.cpp TARGET_DIRECTORY slamperf PROPERTIES COMPILE_DEFINITIONS "SLAMPERF_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\"")
target_link_libraries(slamperf PRIVATE slamperf_boards)
