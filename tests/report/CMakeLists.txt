# slamperf report: Python unit tests of the package, and the end-to-end test that builds a
# report from real runs and checks it in headless Chromium.
add_test(NAME report.units
  COMMAND ${SLAMPERF_PYTHON} -m unittest -v test_report_units
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(report.units PROPERTIES
  ENVIRONMENT "SLAMPERF_REPORT_DIR=${PROJECT_SOURCE_DIR}/report;MPLBACKEND=Agg;PYTHONDONTWRITEBYTECODE=1"
  TIMEOUT 300)

if(NOT CMAKE_CROSSCOMPILING AND TARGET opencv-rgbd AND TARGET kfusion-cpp)
  add_test(NAME report.end_to_end
    COMMAND ${SLAMPERF_PYTHON} -m unittest -v test_report_e2e
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(report.end_to_end PROPERTIES
    ENVIRONMENT "SLAMPERF_BINARY_DIR=${CMAKE_BINARY_DIR};SLAMPERF_SOURCE_DIR=${PROJECT_SOURCE_DIR};MPLBACKEND=Agg;PYTHONDONTWRITEBYTECODE=1"
    LABELS slow TIMEOUT 1200)
endif()
