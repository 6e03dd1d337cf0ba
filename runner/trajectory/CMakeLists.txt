# slamperf_trajectory: the Trajectory type and its file readers/writers (TUM, KITTI, EuRoC csv,
# Redwood .log).
add_library(slamperf_trajectory STATIC
  trajectory.cpp
  trajectory_format.cpp
  trajectory_io.cpp
  text_lines.cpp
  pose_checks.cpp
  tum_reader.cpp
  kitti_reader.cpp
  euroc_reader.cpp
  redwood_log_reader.cpp)
add_library(slamperf::trajectory ALIAS slamperf_trajectory)
target_link_libraries(slamperf_trajectory PUBLIC slamperf::common Eigen3::Eigen)
slamperf_target_defaults(slamperf_trajectory)
