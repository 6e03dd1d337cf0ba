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
    host.declare_bool("icp-on-device",
                      "run the ICP loop's solves on the device, no host round trip per iteration (needs fp64)", true);
  }

 protected:
  std::unique_ptr<Backend> make_backend(const BackendSetup& setup) override {
    const Host h = host();
    const cl::DeviceChoice choice{h.get_string("opencl-platform"), h.get_string("opencl-device")};
    auto backend = std::make_unique<OpenclBackend>(setup, choice, [h](int64_t bytes) { h.gpu_memory(bytes); });
    const bool want_device_icp = h.get_bool("icp-on-device");
    backend->set_icp_on_device(want_device_icp);
    char msg[240];
    std::snprintf(msg, sizeof msg, "kfusion-opencl: kernel build %.3f s, first launch (warm-up) %.3f s; ICP loop on the %s",
                  backend->startup().build_seconds, backend->startup().first_launch_seconds,
                  backend->icp_on_device() ? "device"
                  : want_device_icp        ? "host (the device has no fp64)"
                                           : "host");
    h.log(SLAMPERF_LOG_INFO, msg);
    return backend;
  }
};

}  // namespace slamperf::kfusion

SLAMPERF_PLUGIN(slamperf::kfusion::KFusionOpencl, "kfusion-opencl", "1.0",
                "KinectFusion (dense TSDF fusion + projective ICP), OpenCL 1.2 kernels",
                SLAMPERF_SENSOR_BIT(SLAMPERF_SENSOR_DEPTH))
