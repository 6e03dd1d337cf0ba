// kfusion-opencl: KinectFusion with the OpenCL 1.2 back-end (PoCL, Mali, NVIDIA).
#include "kfusion_algorithm.h"
#include "opencl_backend.h"

#include <cstdio>

namespace slamperf::kfusion {

class KFusionOpencl final : public KFusionAlgorithm {
 public:
  explicit KFusionOpencl(Host host) : KFusionAlgorithm(host) {
    host.declare_string("opencl-platform", "OpenCL platform: index or name substring (empty = any)", "");
    host.declare_string("opencl-device", "OpenCL device: index or name substring (empty = first)", "");
  }

 protected:
  std::unique_ptr<Backend> make_backend(const BackendSetup& setup) override {
    const Host h = host();
    const cl::DeviceChoice choice{h.get_string("opencl-platform"), h.get_string("opencl-device")};
    auto backend = std::make_unique<OpenclBackend>(setup, choice, [h](int64_t bytes) { h.gpu_memory(bytes); });
    char msg[160];
    std::snprintf(msg, sizeof msg, "kfusion-opencl: kernel build %.3f s, first launch (warm-up) %.3f s",
                  backend->startup().build_seconds, backend->startup().first_launch_seconds);
    h.log(SLAMPERF_LOG_INFO, msg);
    return backend;
  }
};

}  // namespace slamperf::kfusion

SLAMPERF_PLUGIN(slamperf::kfusion::KFusionOpencl, "kfusion-opencl", "1.0",
                "KinectFusion (dense TSDF fusion + projective ICP), OpenCL 1.2 kernels",
                SLAMPERF_SENSOR_BIT(SLAMPERF_SENSOR_DEPTH))
