# slamperf_convert: dataset converters (TUM RGB-D, ICL-NUIM, EuRoC MAV, RGB-D folders) and the
# `convert` command. Writes containers through slamperf::dataset.
add_library(slamperf_convert STATIC
  text_table.cpp
  tum_association.cpp
  freiburg_camera.cpp
  pixel_rows.cpp
  png_source.cpp
  jpeg_source.cpp
  image_codec_module.cpp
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
  PRIVATE PkgConfig::LIBPNG PkgConfig::LIBJPEG yaml-cpp Threads::Threads ${CMAKE_DL_LIBS})
slamperf_target_defaults(slamperf_convert)

# The optional codec module for the formats other than PNG and JPEG, loaded only by `convert`
# (image_codec_module.cpp), so OpenCV's codec stack never loads into the runner otherwise.
add_library(slamperf_opencv_codecs MODULE opencv_codecs/opencv_codecs.cpp)
target_include_directories(slamperf_opencv_codecs PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(slamperf_opencv_codecs PRIVATE opencv_core opencv_imgcodecs)
set_target_properties(slamperf_opencv_codecs PROPERTIES
  CXX_VISIBILITY_PRESET hidden
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/${SLAMPERF_RUNTIME_MODULE_DIR})
slamperf_target_defaults(slamperf_opencv_codecs)
install(TARGETS slamperf_opencv_codecs LIBRARY DESTINATION ${SLAMPERF_RUNTIME_MODULE_DIR})

target_sources(slamperf PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/cmd_convert.cpp)
target_link_libraries(slamperf PRIVATE slamperf::convert)
add_dependencies(slamperf slamperf_opencv_codecs)

if(SLAMPERF_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
