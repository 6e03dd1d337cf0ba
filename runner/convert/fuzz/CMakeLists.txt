# libFuzzer target for the text index files the converters and `eval` read: TUM lists and
# trajectories, EuRoC csv, KITTI poses, Redwood .log (preset `fuzz`, scripts/run-fuzzers.sh).
# Only the parsers are compiled in, not the image converters behind them.
add_executable(fuzz_index_files fuzz_index_files.cpp ${CMAKE_CURRENT_SOURCE_DIR}/../text_table.cpp)
target_include_directories(fuzz_index_files PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(fuzz_index_files PRIVATE slamperf::trajectory)
target_link_options(fuzz_index_files PRIVATE -fsanitize=fuzzer)
slamperf_target_defaults(fuzz_index_files)
