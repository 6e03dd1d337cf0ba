# slamperf_cloud: point clouds on disk (PLY vertices in, binary PLY out). Below every feature
# that reads or writes clouds: the converters, the runner and the reconstruction metrics.
add_library(slamperf_cloud STATIC
  ply_reader.cpp
  ply_writer.cpp)
add_library(slamperf::cloud ALIAS slamperf_cloud)
target_link_libraries(slamperf_cloud PUBLIC slamperf::common)
slamperf_target_defaults(slamperf_cloud)
