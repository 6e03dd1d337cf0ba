# Harness overhead of `slamperf run` (no-op plugin, 10,000 frames of 640x480 RGB-D).
# Run: cmake --build <build> --target bench_harness_overhead && <build>/bin/bench_harness_overhead
add_executable(bench_harness_overhead harness_overhead.cpp)
slamperf_target_defaults(bench_harness_overhead)
target_link_libraries(bench_harness_overhead PRIVATE slamperf::dataset slamperf::sdk nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS})
target_compile_definitions(bench_harness_overhead PRIVATE SLAMPERF_BENCH_BUILD_DIR="${CMAKE_BINARY_DIR}")
if(TARGET test-noop)
  add_dependencies(bench_harness_overhead slamperf test-noop)
endif()
