# slamperf_metrics: trajectory accuracy as evo / the KITTI devkit compute it. Pure math (no file
# I/O); the `slamperf eval` command (cmd_eval.cpp) reads the files and prints.
add_library(slamperf_metrics STATIC
  statistics.cpp
  association.cpp
  umeyama.cpp
  alignment.cpp
  pose_errors.cpp
  kitti_segments.cpp
  evaluate.cpp)
add_library(slamperf::metrics ALIAS slamperf_metrics)
target_link_libraries(slamperf_metrics PUBLIC slamperf::trajectory Eigen3::Eigen
                      nlohmann_json::nlohmann_json)
slamperf_target_defaults(slamperf_metrics)

target_sources(slamperf PRIVATE cmd_eval.cpp eval_table.cpp)
target_link_libraries(slamperf PRIVATE slamperf::metrics)
