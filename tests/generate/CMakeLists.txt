# Tests of the synthetic scene generator (runner/generate) and `slamperf generate`.
slamperf_add_test(test_generate
  SOURCES test_scene.cpp test_trajectory.cpp test_render.cpp test_generator.cpp
          test_cmd_generate.cpp generated_sequence.cpp
  LIBS slamperf::generate slamperf::dataset Eigen3::Eigen opencv_core opencv_features2d)
add_dependencies(test_generate slamperf)
