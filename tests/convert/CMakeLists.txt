# Converter tests: building blocks, the four converters on real sample data, and the CLI.
add_library(slamperf_convert_test_helpers STATIC convert_test_helpers.cpp)
target_link_libraries(slamperf_convert_test_helpers PUBLIC slamperf::convert slamperf::dataset
  slamperf_test_support GTest::gtest PRIVATE opencv_core opencv_imgproc opencv_imgcodecs)
slamperf_target_defaults(slamperf_convert_test_helpers)

slamperf_add_test(test_convert
  SOURCES test_convert_parsing.cpp test_convert_tum.cpp test_convert_iclnuim.cpp
          test_convert_euroc.cpp test_convert_rgbd_folder.cpp
  LIBS slamperf_convert_test_helpers slamperf::convert opencv_core opencv_imgcodecs Eigen3::Eigen)

slamperf_add_test(test_image_decoder SOURCES test_image_decoder.cpp
  LIBS slamperf_convert_test_helpers slamperf::convert opencv_core opencv_imgproc opencv_imgcodecs
       PkgConfig::LIBPNG PkgConfig::LIBJPEG)
add_dependencies(test_image_decoder slamperf_opencv_codecs)

slamperf_add_test(test_convert_cli SOURCES test_convert_cli.cpp test_convert_hostile.cpp LIBS slamperf_convert_test_helpers)
# test-stereo-imu (tests/run/plugins): sensor matching of a converted TUM folder.
add_dependencies(test_convert_cli slamperf test-stereo-imu)
