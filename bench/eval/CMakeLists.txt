# bench_eval: the metrics library against the straightforward reference of the test suite
# (tests/metrics/reference_metrics.h) on KITTI 00 (the `slamperf eval` process: bench_footprint).
# One command: build/host/bin/bench_eval [--repeat N]
add_executable(bench_eval bench_eval.cpp)
target_include_directories(bench_eval PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(bench_eval PRIVATE slamperf::metrics Boost::program_options)
target_compile_definitions(bench_eval PRIVATE SLAMPERF_DEFAULT_SHARED_DATA="${SLAMPERF_SHARED_DATA}")
slamperf_target_defaults(bench_eval)
