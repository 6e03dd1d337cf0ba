# bench_convert: conversion throughput (frames/s, MB/s) against plain OpenCV decoding of the
# same PNGs in the same run (EuRoC sample and a TUM sequence built from the real pair).
#   build/host/bin/bench_convert [--repeat N] [--tum-frames N] [--threads N]
add_executable(bench_convert bench_convert.cpp)
target_link_libraries(bench_convert PRIVATE slamperf::convert opencv_core opencv_imgcodecs Boost::program_options)
target_compile_definitions(bench_convert PRIVATE SLAMPERF_DEFAULT_SHARED_DATA="${SLAMPERF_SHARED_DATA}")
slamperf_target_defaults(bench_convert)
