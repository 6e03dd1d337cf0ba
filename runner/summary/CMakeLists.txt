# The compact terminal table printed after every `slamperf run`, and `slamperf summary <outdir>`.
add_library(slamperf_summary STATIC summary_table.cpp)
add_library(slamperf::summary ALIAS slamperf_summary)
target_link_libraries(slamperf_summary PUBLIC slamperf::common nlohmann_json::nlohmann_json)
slamperf_target_defaults(slamperf_summary)
target_sources(slamperf PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/cmd_summary.cpp)
target_link_libraries(slamperf PRIVATE slamperf_summary)
