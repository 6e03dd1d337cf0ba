# slamperf_sweep: `slamperf sweep PLAN.yaml` (docs/sweep.md) and the job engines (local, GNU
# parallel, Slurm) that `slamperf explore --engine` shares: job_engine.h.
add_library(slamperf_sweep STATIC
  child_process.cpp
  job_engine.cpp
  engine_local.cpp
  engine_parallel.cpp
  engine_slurm.cpp
  sweep_plan.cpp
  sweep_jobs.cpp)
add_library(slamperf::sweep ALIAS slamperf_sweep)
target_include_directories(slamperf_sweep PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(slamperf_sweep PUBLIC slamperf::common slamperf::deploy slamperf::run nlohmann_json::nlohmann_json
                      PRIVATE yaml-cpp slamperf_boards Threads::Threads)
slamperf_target_defaults(slamperf_sweep)

target_sources(slamperf PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/cmd_sweep.cpp)
target_link_libraries(slamperf PRIVATE slamperf_sweep Boost::program_options)
