# Tests of `slamperf explore` (left out with the command when pagmo2 is missing).
if(NOT TARGET slamperf_explore)
  return()
endif()
slamperf_add_plugin(test-tradeoff SOURCES plugins/test_tradeoff.cpp)
slamperf_add_test(test_explore
  SOURCES explore_test_data.cpp test_explore_space.cpp test_explore_cli.cpp
  LIBS slamperf_explore slamperf_generate)
add_dependencies(test_explore slamperf test-tradeoff)
