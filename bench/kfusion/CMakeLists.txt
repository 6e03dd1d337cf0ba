# bench/kfusion: `kfusion_bench` (or `cmake --build <dir> --target bench_kfusion`) runs
# kfusion-cpp, kfusion-opencl and the opencv-rgbd ICP baseline on one generated sequence.
if(NOT TARGET kfusion_test_harness OR NOT TARGET kfusion_cpu)
  message(STATUS "slamperf: bench/kfusion skipped (needs kfusion-cpp and the test harness)")
  return()
endif()
add_executable(kfusion_bench kfusion_bench.cpp)
target_link_libraries(kfusion_bench PRIVATE kfusion_test_harness kfusion_cpu)
target_compile_definitions(kfusion_bench PRIVATE
  SLAMPERF_BENCH_PLUGIN_PATH="${SLAMPERF_PLUGIN_OUTPUT_DIR}"
  SLAMPERF_BENCH_POCL_CACHE="${CMAKE_BINARY_DIR}/pocl-cache")
slamperf_target_defaults(kfusion_bench)
foreach(p kfusion-cpp kfusion-opencl opencv-rgbd)
  if(TARGET ${p})
    add_dependencies(kfusion_bench ${p})
  endif()
endforeach()
add_custom_target(bench_kfusion COMMAND kfusion_bench USES_TERMINAL DEPENDS kfusion_bench)
