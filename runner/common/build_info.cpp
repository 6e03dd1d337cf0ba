#include "runner/common/build_info.h"

#include <slamperf/build_info.h>

namespace slamperf {

const BuildInfo& build_info() {
  static const BuildInfo info{
      SLAMPERF_VERSION_STRING,
      SLAMPERF_GIT_HASH,
      SLAMPERF_TARGET_ARCH,
      {{"hwloc", SLAMPERF_HAVE_HWLOC != 0},
       {"papi", SLAMPERF_HAVE_PAPI != 0},
       {"libgpiod", SLAMPERF_HAVE_GPIOD != 0},
       {"opencl", SLAMPERF_HAVE_OPENCL != 0},
       {"opencv-rgbd", SLAMPERF_HAVE_OPENCV_RGBD != 0}}};
  return info;
}

}  // namespace slamperf
