# KinectFusion tests: plugin behaviour through the C ABI (a small host harness that dlopens the
# plugin), accuracy on synthetic room sequences, back-end agreement, and kernel-level
# comparisons of the OpenCL kernels with their CPU counterparts.
if(NOT TARGET kfusion-cpp)
  message(STATUS "slamperf: kfusion tests skipped (kfusion-cpp is not built)")
  return()
endif()
add_library(kfusion_test_harness STATIC plugin_harness.cpp synthetic_scene.cpp sequence_run.cpp)
target_include_directories(kfusion_test_harness PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(kfusion_test_harness PUBLIC slamperf::sdk Eigen3::Eigen ${CMAKE_DL_LIBS})
target_compile_options(kfusion_test_harness PRIVATE -O2)
slamperf_target_defaults(kfusion_test_harness)

slamperf_add_test(test_kfusion_plugin SOURCES test_kfusion_plugin.cpp LIBS kfusion_test_harness nlohmann_json::nlohmann_json)
add_dependencies(test_kfusion_plugin slamperf)
add_dependencies(test_kfusion_plugin kfusion-cpp)
# The 300-frame accuracy runs are numeric checks of optimised code: too slow under the
# sanitizers, which the plugin and kernel tests already exercise.
if(NOT SLAMPERF_SANITIZE)
  slamperf_add_test(test_kfusion_accuracy SOURCES test_kfusion_accuracy.cpp LIBS kfusion_test_harness
                    LABELS slow TIMEOUT 900)
  add_dependencies(test_kfusion_accuracy kfusion-cpp)
endif()
slamperf_add_test(test_kfusion_tum SOURCES test_kfusion_tum.cpp LIBS kfusion_test_harness opencv_imgcodecs opencv_core)
add_dependencies(test_kfusion_tum kfusion-cpp)
# kfusion-cpp's TSDF row kernels: portable vs a plain reference, AVX-512 vs portable bit for bit.
# The reference must round like the kernels: no fused multiply-adds (aarch64 has FMA).
slamperf_add_test(test_kfusion_integration SOURCES test_kfusion_integration.cpp LIBS kfusion_test_harness kfusion_cpu)
set_source_files_properties(test_kfusion_integration.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
# kfusion-cpp's line clipping (cpu/line_clipper.h): the ranges hold every voxel that can project.
slamperf_add_test(test_kfusion_line_clipper SOURCES test_kfusion_line_clipper.cpp LIBS kfusion_cpu)
set_source_files_properties(test_kfusion_line_clipper.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
# kfusion-cpp's work sharing over rows and slices (cpu/run_split.h): every index once, runs kept.
slamperf_add_test(test_kfusion_run_split SOURCES test_kfusion_run_split.cpp LIBS kfusion_cpu)
# kfusion-cpp's 16-ray raycast against the one-ray march, bit for bit.
slamperf_add_test(test_kfusion_raycast SOURCES test_kfusion_raycast.cpp LIBS kfusion_test_harness kfusion_cpu)
# kfusion-cpp's depth filter (vectorised, padded) against SLAMBench's bilateral filter, and bit
# for bit against its sums tap by tap, which must round like the filter: no fused multiply-adds.
slamperf_add_test(test_kfusion_depth_filter SOURCES test_kfusion_depth_filter.cpp LIBS kfusion_cpu)
set_source_files_properties(test_kfusion_depth_filter.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
# kfusion-cpp's ICP rows (vectorised) against SLAMBench's track-and-reduce. The plain reference
# must round like the kernel (cpu/icp_reduction.cpp): no fused multiply-adds (aarch64 has FMA).
slamperf_add_test(test_kfusion_icp SOURCES test_kfusion_icp.cpp LIBS kfusion_cpu)
set_source_files_properties(test_kfusion_icp.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
if(TARGET kfusion-opencl)
  add_dependencies(test_kfusion_plugin kfusion-opencl)
  if(TARGET test_kfusion_accuracy)
    add_dependencies(test_kfusion_accuracy kfusion-opencl)
  endif()
  add_dependencies(test_kfusion_tum kfusion-opencl)
  slamperf_add_test(test_kfusion_kernels OPENCL SOURCES test_kfusion_kernels.cpp
                    LIBS kfusion_test_harness kfusion_cpu kfusion_opencl_backend)
  # End to end through the CLI: `slamperf generate` sequences, one `slamperf run` of both
  # back-ends, accuracy and agreement from summary.json and the .tum files.
  if(NOT SLAMPERF_SANITIZE)
    slamperf_add_test(test_kfusion_run SOURCES test_kfusion_run.cpp
                      LIBS kfusion_test_harness nlohmann_json::nlohmann_json Eigen3::Eigen
                      LABELS slow TIMEOUT 1800)
    add_dependencies(test_kfusion_run slamperf kfusion-cpp kfusion-opencl)
  endif()
endif()
# TUM-layout and ICL-NUIM-layout directories given straight to `slamperf run` (converted on the fly).
slamperf_add_test(test_kfusion_layouts SOURCES test_kfusion_layouts.cpp LIBS nlohmann_json::nlohmann_json)
add_dependencies(test_kfusion_layouts slamperf kfusion-cpp)
# The reconstruction error through the CLI: kfusion-cpp's final cloud in summary.json and
# `slamperf eval-cloud` on the same files.
if(NOT SLAMPERF_SANITIZE)
  slamperf_add_test(test_kfusion_rer SOURCES test_kfusion_rer.cpp LIBS nlohmann_json::nlohmann_json)
  add_dependencies(test_kfusion_rer slamperf kfusion-cpp)
endif()
