# bench_footprint: the runner's start-up, `slamperf eval` as a process against evo's, the shared
# libraries it loads and its RSS during a run. One command: build/host/bin/bench_footprint
add_executable(bench_footprint bench_footprint.cpp)
target_link_libraries(bench_footprint PRIVATE slamperf::deploy)
target_compile_definitions(bench_footprint PRIVATE
  SLAMPERF_DEFAULT_SHARED_DATA="${SLAMPERF_SHARED_DATA}"
  SLAMPERF_EXE="$<TARGET_FILE:slamperf>")
add_dependencies(bench_footprint slamperf)
if(TARGET test-noop)
  add_dependencies(bench_footprint test-noop)
endif()
slamperf_target_defaults(bench_footprint)
