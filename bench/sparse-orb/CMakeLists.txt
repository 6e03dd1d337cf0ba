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
# `bench_sparse_orb_slam`: the whole plugins against kfusion-cpp and opencv-rgbd on one sequence
# (bench/sparse-orb/sparse_orb_slam_bench.py; run the script itself for --input and --rounds).
add_custom_target(bench_sparse_orb_slam
  COMMAND ${SLAMPERF_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/sparse_orb_slam_bench.py --slamperf $<TARGET_FILE:slamperf>
  USES_TERMINAL)
foreach(p slamperf sparse-orb sparse-orb-opencl kfusion-cpp opencv-rgbd)
  if(TARGET ${p})
    add_dependencies(bench_sparse_orb_slam ${p})
  endif()
endforeach()
