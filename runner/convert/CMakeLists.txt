# slamperf_convert: dataset converters (TUM RGB-D, ICL-NUIM, EuRoC MAV, RGB-D folders) and the
# `convert` command. Writes containers through slamperf::dataset.
add_library(slamperf_convert STATIC
  text_table.cpp
  tum_association.cpp
  freiburg_camera.cpp
  image_decoder.cpp
  image_pipeline.cpp
  converter_common.cpp
  euroc_sensor_yaml.cpp
  tum_converter.cpp
  iclnuim_converter.cpp
  euroc_converter.cpp
  rgbd_folder_converter.cpp
  convert_directory.cpp)
add_library(slamperf::convert ALIAS slamperf_convert)
target_link_libraries(slamperf_convert
  PUBLIC slamperf::common slamperf::cloud slamperf::dataset slamperf::trajectory Eigen3::Eigen
  PRIVATE opencv_core opencv_imgproc opencv_imgcodecs yaml-cpp Threads::Threads)
slamperf_target_defaults(slamperf_convert)

target_sources(slamperf PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/cmd_convert.cpp)
target_link_libraries(slamperf PRIVATE slamperf::convert)
