// Test plugin that needs stereo grey cameras and an IMU, for the "dataset lacks the sensors"
// error on an RGB-D dataset.
#include <slamperf/plugin.hpp>

namespace {

class StereoImu : public slamperf::Algorithm {
 public:
  explicit StereoImu(slamperf::Host host) : Algorithm(host) {}
  bool init(std::span<const slamperf_sensor_info>) override { return true; }
  bool update_frame(const slamperf_frame&) override { return false; }
  bool process_once() override { return true; }
  bool update_outputs(slamperf_outputs&) override { return true; }
};

}  // namespace

SLAMPERF_PLUGIN(StereoImu, "test-stereo-imu", "1.0", "needs stereo + IMU",
                SLAMPERF_SENSOR_BIT(SLAMPERF_SENSOR_GREY) | SLAMPERF_SENSOR_BIT_STEREO |
                    SLAMPERF_SENSOR_BIT(SLAMPERF_SENSOR_IMU))
