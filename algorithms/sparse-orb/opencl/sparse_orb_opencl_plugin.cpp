// sparse-orb-opencl: the sparse feature SLAM with ORB extraction as OpenCL 1.2 kernels.
#include "opencl_extractor.h"
#include "sparse_algorithm.h"

#include <cstdio>

namespace slamperf::sparse_orb {

class SparseOrbOpencl final : public SparseAlgorithm {
 public:
  explicit SparseOrbOpencl(Host host) : SparseAlgorithm(host) {
    host.declare_string("opencl-platform", "OpenCL platform: index or name substring (empty = any)", "");
    host.declare_string("opencl-device", "OpenCL device: index or name substring (empty = first)", "");
  }

 protected:
  std::unique_ptr<FeatureExtractor> make_extractor(const ExtractorConfig& config, int width, int height) override {
    const Host h = host();
    const ::slamperf::opencl::DeviceChoice choice{h.get_string("opencl-platform"), h.get_string("opencl-device")};
    auto extractor =
        std::make_unique<OpenclExtractor>(config, width, height, choice, [h](int64_t bytes) { h.gpu_memory(bytes); });
    char msg[200];
    std::snprintf(msg, sizeof msg, "sparse-orb-opencl: kernel build %.3f s, first launch (warm-up) %.3f s",
                  extractor->build_seconds(), extractor->warm_up_seconds());
    h.log(SLAMPERF_LOG_INFO, msg);
    return extractor;
  }
};

}  // namespace slamperf::sparse_orb

SLAMPERF_PLUGIN(slamperf::sparse_orb::SparseOrbOpencl, "sparse-orb-opencl", "0.1",
                "Sparse ORB feature SLAM (ORB-SLAM2-style tracking against a local map), stereo, RGB-D "
                "as virtual stereo or monocular, ORB extraction as OpenCL 1.2 kernels",
                SLAMPERF_SENSOR_BIT(SLAMPERF_SENSOR_GREY) | SLAMPERF_SENSOR_BIT_STEREO,
                SLAMPERF_SENSOR_BIT(SLAMPERF_SENSOR_RGB) | SLAMPERF_SENSOR_BIT(SLAMPERF_SENSOR_DEPTH),
                SLAMPERF_SENSOR_BIT(SLAMPERF_SENSOR_GREY), SLAMPERF_SENSOR_BIT(SLAMPERF_SENSOR_RGB))
