# slamperf_deploy: boards over ssh — `slamperf sysroot pull` (and the ssh/rsync layer that
# deploy/remote use). docs/boards-and-cross.md.
add_library(slamperf_deploy STATIC
  remote_target.cpp
  process.cpp
  remote_shell.cpp
  sysroot_pull.cpp)
add_library(slamperf::deploy ALIAS slamperf_deploy)
target_include_directories(slamperf_deploy PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(slamperf_deploy PUBLIC slamperf::common)
slamperf_target_defaults(slamperf_deploy)

target_sources(slamperf PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/cmd_sysroot.cpp)
target_link_libraries(slamperf PRIVATE slamperf_deploy Boost::program_options)
