// main() of every test executable: points the tests (and the processes they start) at the
// build tree, the sources and ../shared/data unless the caller already did.
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

int main(int argc, char** argv) {
  const std::string bin = SLAMPERF_DEFAULT_BINARY_DIR;
  setenv("SLAMPERF_SHARED_DATA", SLAMPERF_DEFAULT_SHARED_DATA, 0);
  setenv("SLAMPERF_BINARY_DIR", bin.c_str(), 0);
  setenv("SLAMPERF_SOURCE_DIR", SLAMPERF_DEFAULT_SOURCE_DIR, 0);
  setenv("SLAMPERF_PLUGIN_PATH", SLAMPERF_DEFAULT_PLUGIN_PATH, 0);
  setenv("POCL_CACHE_DIR", (bin + "/pocl-cache").c_str(), 0);
  setenv("OPENCV_OPENCL_DEVICE", "disabled", 0);  // deterministic OpenCV CPU paths
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
