# Sparse feature SLAM (ORB-SLAM2's tracking recipe), one description of tracking and mapping
# (core/) and extraction back-ends, each its own plugin: sparse-orb (ORB on the CPU, cpu/).
add_library(sparse_orb_core STATIC
  core/camera.cpp
  core/camera_model.cpp
  core/frame.cpp
  core/frame_pose.cpp
  core/local_bundle_adjuster.cpp
  core/local_mapping.cpp
  core/map.cpp
  core/mapping_worker.cpp
  core/mono_point_maker.cpp
  core/point_fuser.cpp
  core/pose_optimizer.cpp
  core/projection_matcher.cpp
  core/relocaliser.cpp
  core/scale_levels.cpp
  core/sparse_algorithm.cpp
  core/sparse_config.cpp
  core/stereo_matcher.cpp
  core/stereo_rectifier.cpp
  core/tracker.cpp
  core/triangulation.cpp
  core/two_view_initialiser.cpp)
target_include_directories(sparse_orb_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/core)
target_link_libraries(sparse_orb_core PUBLIC slamperf::sdk Eigen3::Eigen opencv_calib3d opencv_imgproc opencv_core slamperf_plugin_ply)
target_compile_options(sparse_orb_core PRIVATE -O2)
slamperf_target_defaults(sparse_orb_core)
set_target_properties(sparse_orb_core PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

add_library(sparse_orb_cpu STATIC cpu/fast_grid.cpp cpu/gaussian_blur.cpp cpu/orb_extractor.cpp cpu/orb_levels.cpp cpu/quadtree.cpp cpu/rotated_brief.cpp)
target_include_directories(sparse_orb_cpu PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/cpu)
target_link_libraries(sparse_orb_cpu PUBLIC sparse_orb_core opencv_features2d opencv_imgproc opencv_core)
target_compile_options(sparse_orb_cpu PRIVATE -O2)
# The FAST scores', the blur's and the descriptor's lane loops, unrolled and vectorised (SSE2 / NEON).
set_source_files_properties(cpu/fast_grid.cpp cpu/gaussian_blur.cpp cpu/rotated_brief.cpp PROPERTIES COMPILE_OPTIONS -O3)
slamperf_target_defaults(sparse_orb_cpu)
set_target_properties(sparse_orb_cpu PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
slamperf_add_plugin(sparse-orb SOURCES cpu/sparse_orb_plugin.cpp LIBS sparse_orb_cpu)

if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/opencl/CMakeLists.txt")
  add_subdirectory(opencl)
endif()
