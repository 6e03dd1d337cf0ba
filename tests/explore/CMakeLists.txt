# Tests of `slamperf explore` (left out with the command when pagmo2 is missing) and of the
# report's explore page.
add_test(NAME report.explore
  COMMAND ${SLAMPERF_PYTHON} -m unittest -v test_report_explore
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(report.explore PROPERTIES
  ENVIRONMENT "SLAMPERF_REPORT_DIR=${PROJECT_SOURCE_DIR}/report;MPLBACKEND=Agg;PYTHONDONTWRITEBYTECODE=1"
  TIMEOUT 120)

if(NOT TARGET slamperf_explore)
  return()
endif()
slamperf_add_plugin(test-tradeoff SOURCES plugins/test_tradeoff.cpp)
slamperf_add_test(test_explore
  SOURCES explore_test_data.cpp test_explore_space.cpp test_explore_cli.cpp
  LIBS slamperf_explore)
add_dependencies(test_explore slamperf test-tradeoff)
