# Sparse feature SLAM tests: the ORB extractor, the motion-only and the local BA as units, and the
# sparse-orb plugin end to end through the CLI on a short generated room.
if(NOT TARGET sparse-orb)
  message(STATUS "slamperf: sparse-orb tests skipped (sparse-orb is not built)")
  return()
endif()
slamperf_add_test(test_sparse_orb_extractor SOURCES test_sparse_orb_extractor.cpp textured_image.cpp
                  LIBS sparse_orb_cpu opencv_imgproc opencv_core)
# The vectorised FAST grid and descriptor against the plain code they replace, exactly.
slamperf_add_test(test_sparse_orb_fast_grid SOURCES test_sparse_orb_fast_grid.cpp textured_image.cpp
                  LIBS sparse_orb_cpu opencv_features2d opencv_imgproc opencv_core)
slamperf_add_test(test_sparse_orb_pose SOURCES test_sparse_orb_pose.cpp LIBS sparse_orb_core)
# The local-mapping thread: its own thread, job replacement, finished on destruction.
slamperf_add_test(test_sparse_orb_mapping_worker SOURCES test_sparse_orb_mapping_worker.cpp LIBS sparse_orb_core)
slamperf_add_test(test_sparse_orb_local_ba SOURCES test_sparse_orb_local_ba.cpp LIBS sparse_orb_core)
# Point fusion: duplicates merged, unmatched features gaining earlier points, misfits left alone.
slamperf_add_test(test_sparse_orb_point_fusion SOURCES test_sparse_orb_point_fusion.cpp LIBS sparse_orb_core)
# Monocular geometry: triangulation and the two-view initialiser on exact synthetic scenes.
slamperf_add_test(test_sparse_orb_two_view SOURCES test_sparse_orb_two_view.cpp LIBS sparse_orb_core)
# Generating and tracking 60 frames at 640x480 takes seconds natively, minutes under qemu-user.
slamperf_add_test(test_sparse_orb_run SOURCES test_sparse_orb_run.cpp LIBS slamperf::cloud nlohmann_json::nlohmann_json
                  LABELS slow TIMEOUT 600)
add_dependencies(test_sparse_orb_run slamperf sparse-orb)
# sparse-orb-opencl's extractor against the CPU one (skips without an OpenCL device).
if(TARGET sparse_orb_opencl)
  slamperf_add_test(test_sparse_orb_opencl OPENCL SOURCES test_sparse_orb_opencl.cpp textured_image.cpp
                    LIBS sparse_orb_opencl opencv_core)
  # Both plugins through the CLI on one generated room: the same trajectory.
  slamperf_add_test(test_sparse_orb_opencl_run SOURCES test_sparse_orb_opencl_run.cpp LIBS nlohmann_json::nlohmann_json
                    LABELS slow TIMEOUT 600)
  add_dependencies(test_sparse_orb_opencl_run slamperf sparse-orb sparse-orb-opencl)
endif()
# Relocalisation: PnP in RANSAC and the relocaliser on a synthetic map; and end to end through
# the CLI on a generated room with a jump (generating 60 frames at 640x480 takes seconds).
slamperf_add_test(test_sparse_orb_reloc SOURCES test_sparse_orb_reloc.cpp LIBS sparse_orb_core)
slamperf_add_test(test_sparse_orb_reloc_run SOURCES test_sparse_orb_reloc_run.cpp
                  LIBS slamperf::dataset nlohmann_json::nlohmann_json LABELS slow TIMEOUT 600)
add_dependencies(test_sparse_orb_reloc_run slamperf sparse-orb)
slamperf_add_test(test_sparse_orb_stereo SOURCES test_sparse_orb_stereo.cpp textured_image.cpp
                  LIBS sparse_orb_cpu opencv_calib3d opencv_imgproc opencv_core)
# Through the C ABI with the kfusion tests' dlopen host.
if(TARGET kfusion_test_harness)
  slamperf_add_test(test_sparse_orb_plugin SOURCES test_sparse_orb_plugin.cpp textured_image.cpp
                    LIBS kfusion_test_harness opencv_imgproc opencv_core)
  add_dependencies(test_sparse_orb_plugin sparse-orb)
endif()
# bench/sparse-orb/sparse_orb_slam_bench.py end to end on a short generated room: it runs the
# five plugins through `slamperf run` and prints the table and every ratio with a number.
if(NOT CMAKE_CROSSCOMPILING AND TARGET sparse-orb-opencl AND TARGET kfusion-cpp AND TARGET opencv-rgbd)
  add_test(NAME bench.sparse_orb_slam
    COMMAND ${SLAMPERF_PYTHON} ${PROJECT_SOURCE_DIR}/bench/sparse-orb/sparse_orb_slam_bench.py
            --slamperf $<TARGET_FILE:slamperf> --frames 12 --rounds 1)
  set_tests_properties(bench.sparse_orb_slam PROPERTIES
    ENVIRONMENT "SLAMPERF_PLUGIN_PATH=${SLAMPERF_PLUGIN_OUTPUT_DIR};POCL_CACHE_DIR=${CMAKE_BINARY_DIR}/pocl-cache"
    PASS_REGULAR_EXPRESSION "fps, sparse-orb / opencv-rgbd: +[0-9.]+.*ATE, kfusion-cpp / sparse-orb: +[0-9.]+.*sparse-orb-opencl / sparse-orb: [0-9.]+"
    TIMEOUT 300)
endif()
