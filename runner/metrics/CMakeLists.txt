# slamperf_metrics: trajectory accuracy as evo / the KITTI devkit compute it, and the
# reconstruction error of point clouds. Pure math (no file I/O); the `slamperf eval` and
# `slamperf eval-cloud` commands read the files and print.
add_library(slamperf_metrics STATIC
  statistics.cpp
  association.cpp
  umeyama.cpp
  alignment.cpp
  pose_errors.cpp
  kitti_segments.cpp
  evaluate.cpp
  cloud_distances.cpp
  reconstruction_error.cpp)
add_library(slamperf::metrics ALIAS slamperf_metrics)
target_link_libraries(slamperf_metrics PUBLIC slamperf::trajectory Eigen3::Eigen
                      nlohmann_json::nlohmann_json PRIVATE nanoflann::nanoflann)
slamperf_target_defaults(slamperf_metrics)

target_sources(slamperf PRIVATE cmd_eval.cpp eval_table.cpp cmd_eval_cloud.cpp recorded_alignment.cpp)
target_link_libraries(slamperf PRIVATE slamperf::metrics slamperf::cloud)
