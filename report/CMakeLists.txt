# slamperf report: a small Python package (matplotlib, numpy, jinja2 from Debian) behind the
# `slamperf report` command, which prepares ground truth and runs it.
find_program(SLAMPERF_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT SLAMPERF_PYTHON)
  find_program(SLAMPERF_PYTHON NAMES python3)
endif()
target_sources(slamperf PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/cmd_report.cpp)
target_link_libraries(slamperf PRIVATE nlohmann_json::nlohmann_json Boost::program_options)
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/cmd_report.cpp TARGET_DIRECTORY slamperf PROPERTIES COMPILE_DEFINITIONS
  "SLAMPERF_REPORT_SOURCE_DIR=\"${CMAKE_CURRENT_SOURCE_DIR}\";SLAMPERF_REPORT_INSTALL_DIR=\"${CMAKE_INSTALL_FULL_DATADIR}/slamperf/python\";SLAMPERF_PYTHON_DEFAULT=\"${SLAMPERF_PYTHON}\"")
install(DIRECTORY slamperf_report DESTINATION ${CMAKE_INSTALL_DATADIR}/slamperf/python
        PATTERN "__pycache__" EXCLUDE)
