// sparse-orb: the sparse feature SLAM with ORB extraction on the CPU.
#include "orb_extractor.h"
#include "sparse_algorithm.h"

namespace slamperf::sparse_orb {

class SparseOrbCpu final : public SparseAlgorithm {
 public:
  explicit SparseOrbCpu(Host host) : SparseAlgorithm(host) {}

 protected:
  std::unique_ptr<FeatureExtractor> make_extractor(const ExtractorConfig& config, int width, int height) override {
    return std::make_unique<OrbExtractor>(config, width, height);
  }
};

}  // namespace slamperf::sparse_orb

SLAMPERF_PLUGIN(slamperf::sparse_orb::SparseOrbCpu, "sparse-orb", "0.1",
                "Sparse ORB feature SLAM (ORB-SLAM2-style tracking against a local map), stereo, RGB-D "
                "as virtual stereo or monocular, ORB extraction on the CPU",
                SLAMPERF_SENSOR_BIT(SLAMPERF_SENSOR_GREY) | SLAMPERF_SENSOR_BIT_STEREO,
                SLAMPERF_SENSOR_BIT(SLAMPERF_SENSOR_RGB) | SLAMPERF_SENSOR_BIT(SLAMPERF_SENSOR_DEPTH),
                SLAMPERF_SENSOR_BIT(SLAMPERF_SENSOR_GREY), SLAMPERF_SENSOR_BIT(SLAMPERF_SENSOR_RGB))
