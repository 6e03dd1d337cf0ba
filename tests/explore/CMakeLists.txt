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
# explore --engine parallel|slurm plays its boards with this machine, like sweep's engine tests:
# a host-build test, not one for the emulated cross stage.
if(NOT CMAKE_CROSSCOMPILING)
  slamperf_add_test(test_explore_engines
    SOURCES explore_test_data.cpp test_explore_engines.cpp ${PROJECT_SOURCE_DIR}/tests/sweep/slurm_fixture.cpp
    LIBS slamperf_explore slamperf::sweep slamperf_sshd_fixture nlohmann_json::nlohmann_json)
  add_dependencies(test_explore_engines slamperf test-tradeoff)
endif()
