# bench_power: sampler cost and achieved rate over the XU3 fixture (see bench_power.cpp).
add_executable(bench_power bench_power.cpp)
target_link_libraries(bench_power PRIVATE slamperf::power)
target_compile_definitions(bench_power PRIVATE SLAMPERF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
slamperf_target_defaults(bench_power)
