// kfusion-cpp: KinectFusion with the OpenMP C++ back-end.
#include "cpu_backend.h"
#include "kfusion_algorithm.h"

namespace slamperf::kfusion {

class KFusionCpp final : public KFusionAlgorithm {
 public:
  explicit KFusionCpp(Host host) : KFusionAlgorithm(host) {}

 protected:
  std::unique_ptr<Backend> make_backend(const BackendSetup& setup) override {
    return std::make_unique<CpuBackend>(setup);
  }
};

}  // namespace slamperf::kfusion

SLAMPERF_PLUGIN(slamperf::kfusion::KFusionCpp, "kfusion-cpp", "1.0",
                "KinectFusion (dense TSDF fusion + projective ICP), C++ with OpenMP",
                SLAMPERF_SENSOR_BIT(SLAMPERF_SENSOR_DEPTH))
