# opencv-rgbd: OpenCV 4.6 contrib cv::rgbd odometry (RgbdOdometry, ICPOdometry, RgbdICPOdometry,
# FastICPOdometry) as a frame-to-keyframe visual odometry plugin — the baseline every other
# algorithm is compared against.
if(NOT SLAMPERF_HAVE_OPENCV_RGBD)
  message(STATUS "slamperf: opencv-rgbd plugin skipped (OpenCV rgbd module not found: install libopencv-contrib-dev)")
  return()
endif()
slamperf_add_plugin(opencv-rgbd
  SOURCES opencv_rgbd_plugin.cpp odometry_factory.cpp rgbd_input.cpp
  LIBS opencv_rgbd opencv_imgproc opencv_core)
