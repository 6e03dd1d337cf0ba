# libFuzzer target for the container reader (configure preset `fuzz`: clang with
# -fsanitize=fuzzer-no-link,address,undefined) and the seed-corpus generator.
# Run both with scripts/run-fuzzers.sh.
add_executable(fuzz_container_reader fuzz_container_reader.cpp)
target_link_libraries(fuzz_container_reader PRIVATE slamperf::dataset)
target_link_options(fuzz_container_reader PRIVATE -fsanitize=fuzzer)
slamperf_target_defaults(fuzz_container_reader)

add_executable(make_fuzz_corpus make_fuzz_corpus.cpp)
target_link_libraries(make_fuzz_corpus PRIVATE slamperf::dataset_samples)
slamperf_target_defaults(make_fuzz_corpus)
