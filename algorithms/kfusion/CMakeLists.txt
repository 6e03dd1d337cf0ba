# KinectFusion, one algorithm description (core/) and two back-ends, each its own plugin:
# kfusion-cpp (C++ with OpenMP, cpu/) and kfusion-opencl (OpenCL 1.2 kernels, opencl/).
add_library(kfusion_core STATIC
  core/block_reach.cpp
  core/kfusion_config.cpp
  core/pose_math.cpp
  core/pipeline.cpp
  core/raw_depth_max.cpp
  core/surface_cloud.cpp
  core/kfusion_algorithm.cpp)
target_include_directories(kfusion_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/core)
target_link_libraries(kfusion_core PUBLIC slamperf::sdk Eigen3::Eigen slamperf_plugin_ply)
slamperf_target_defaults(kfusion_core)
# block_reach.cpp's byte loops and raw_depth_max.cpp's, vectorised (cloned for AVX-512 and AVX2, core/simd_clones.h).
set_source_files_properties(core/block_reach.cpp core/raw_depth_max.cpp PROPERTIES COMPILE_OPTIONS -O3)
set_target_properties(kfusion_core PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

if(NOT OpenMP_CXX_FOUND)
  message(STATUS "slamperf: kfusion-cpp skipped (OpenMP not found: install libomp-dev or use GCC)")
else()
  add_library(kfusion_cpu STATIC cpu/cpu_backend.cpp cpu/depth_filter.cpp cpu/icp_reduction.cpp cpu/line_clipper.cpp
              cpu/pyramid_maps.cpp cpu/raycast_packets_avx512.cpp cpu/tsdf_integration.cpp
              cpu/tsdf_integration_avx512.cpp)
  target_include_directories(kfusion_cpu PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/cpu)
  target_link_libraries(kfusion_cpu PUBLIC kfusion_core OpenMP::OpenMP_CXX)
  # -fno-math-errno / -fno-trapping-math: no errno from sqrt and no FP-exception flags to keep
  # (neither changes a computed value nor the instruction set), which lets the branch-free
  # inner loops (integration) be if-converted and vectorised.
  target_compile_options(kfusion_cpu PRIVATE -O3 -fno-math-errno -fno-trapping-math)
  # The AVX-512 kernel must round exactly like the portable loop: GCC would otherwise fuse its
  # multiply-adds (AVX-512 has FMA; the portable x86-64 clones have none, aarch64 has it).
  # The same for the depth filter, the pyramid's rows, the ICP rows and the line clipping, whose
  # loops are cloned for AVX-512 and AVX2, and for the lines' projections the back-end makes
  # (cpu_backend.cpp), which the tests make with the same function.
  set_source_files_properties(cpu/tsdf_integration.cpp cpu/tsdf_integration_avx512.cpp cpu/raycast_packets_avx512.cpp
                              cpu/depth_filter.cpp cpu/pyramid_maps.cpp cpu/icp_reduction.cpp cpu/line_clipper.cpp
                              cpu/cpu_backend.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
  slamperf_target_defaults(kfusion_cpu)
  set_target_properties(kfusion_cpu PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  slamperf_add_plugin(kfusion-cpp SOURCES cpu/kfusion_cpp_plugin.cpp LIBS kfusion_cpu)
  # libgomp's idle worker threads outlive dlclose(): keep the plugin (and libgomp) mapped.
  target_link_options(kfusion-cpp PRIVATE -Wl,-z,nodelete)
endif()

if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/opencl/CMakeLists.txt")
  add_subdirectory(opencl)
endif()
