# The opencv-rgbd baseline through `slamperf run` on a generated sequence.
if(TARGET opencv-rgbd)
  slamperf_add_test(test_opencv_rgbd SOURCES test_opencv_rgbd.cpp LIBS nlohmann_json::nlohmann_json
                    LABELS slow TIMEOUT 900)
  add_dependencies(test_opencv_rgbd slamperf opencv-rgbd)
endif()
