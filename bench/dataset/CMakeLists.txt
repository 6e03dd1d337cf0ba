# bench_dataset: container read throughput (raw mmap / pread, lz4, zstd) against memcpy of the
# same bytes, and compressed size ratios, on real TUM frames. One command:
#   build/host/bin/bench_dataset [--frames N]
if(NOT TARGET opencv_imgcodecs)
  message(STATUS "bench_dataset: OpenCV imgcodecs not found, benchmark not built")
  return()
endif()
add_executable(bench_dataset bench_dataset.cpp bench_frames.cpp)
target_link_libraries(bench_dataset PRIVATE slamperf::dataset opencv_core opencv_imgproc opencv_imgcodecs Boost::program_options)
target_compile_definitions(bench_dataset PRIVATE SLAMPERF_DEFAULT_SHARED_DATA="${SLAMPERF_SHARED_DATA}")
slamperf_target_defaults(bench_dataset)
