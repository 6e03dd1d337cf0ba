# bench_explore: NSGA-II and TPE against random search at equal budget on a generated sequence, with
# the test-tradeoff plugin (per-frame work against trajectory error, over int, log, choice and
# vector parameters); hypervolume ratio printed. One command: build/host/bin/bench_explore
# The plugin comes from the test suite (tests/explore).
if(NOT TARGET slamperf_explore OR NOT TARGET test-tradeoff)
  return()
endif()
add_executable(bench_explore bench_explore.cpp)
target_link_libraries(bench_explore PRIVATE slamperf::explore Boost::program_options)
slamperf_target_defaults(bench_explore)
add_dependencies(bench_explore slamperf test-tradeoff)
