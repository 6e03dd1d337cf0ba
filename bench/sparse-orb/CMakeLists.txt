# bench/sparse-orb: `sparse_orb_bench` (or `cmake --build <dir> --target bench_sparse_orb`) times
# ORB extraction per frame: sparse-orb's CPU extractor against cv::ORB, and the OpenCL extractor
# against the CPU one, on the same images in the same run.
if(NOT TARGET sparse_orb_cpu)
  message(STATUS "slamperf: bench/sparse-orb skipped (sparse-orb is not built)")
  return()
endif()
add_executable(sparse_orb_bench sparse_orb_bench.cpp ${PROJECT_SOURCE_DIR}/tests/sparse-orb/textured_image.cpp)
target_include_directories(sparse_orb_bench PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(sparse_orb_bench PRIVATE sparse_orb_cpu opencv_features2d opencv_imgcodecs opencv_imgproc opencv_core)
slamperf_target_defaults(sparse_orb_bench)
add_custom_target(bench_sparse_orb COMMAND sparse_orb_bench USES_TERMINAL DEPENDS sparse_orb_bench)
if(TARGET sparse_orb_opencl)
  target_link_libraries(sparse_orb_bench PRIVATE sparse_orb_opencl)
  target_compile_definitions(sparse_orb_bench PRIVATE SLAMPERF_BENCH_HAVE_OPENCL)
endif()
