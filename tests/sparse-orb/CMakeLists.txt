# Sparse feature SLAM tests: the ORB extractor and the motion-only BA as units.
if(NOT TARGET sparse-orb)
  message(STATUS "slamperf: sparse-orb tests skipped (sparse-orb is not built)")
  return()
endif()
slamperf_add_test(test_sparse_orb_extractor SOURCES test_sparse_orb_extractor.cpp textured_image.cpp
                  LIBS sparse_orb_cpu opencv_imgproc opencv_core)
slamperf_add_test(test_sparse_orb_pose SOURCES test_sparse_orb_pose.cpp LIBS sparse_orb_core)
