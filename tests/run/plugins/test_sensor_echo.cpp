// Test plugin that prefers stereo grey cameras and also works monocular: it logs the sensors
// init received and flags any frame of a sensor it was not given, so tests can check what the
// runner delivered.
#include <slamperf/plugin.hpp>

#include <algorithm>
#include <string>
#include <vector>

namespace {

class SensorEcho : public slamperf::Algorithm {
 public:
  explicit SensorEcho(slamperf::Host host) : Algorithm(host) {}
  bool init(std::span<const slamperf_sensor_info> sensors) override {
    std::string names;
    for (const auto& s : sensors) {
      ids_.push_back(s.id);
      names += (names.empty() ? "" : ",") + std::string(s.name);
    }
    host().log(SLAMPERF_LOG_WARNING, "init: " + names);
    return !ids_.empty();
  }
  bool update_frame(const slamperf_frame& frame) override {
    if (std::find(ids_.begin(), ids_.end(), frame.sensor_id) == ids_.end() && !flagged_) {
      host().log(SLAMPERF_LOG_WARNING, "frame of sensor " + std::to_string(frame.sensor_id) + " not asked for");
      flagged_ = true;
    }
    return frame.sensor_id == ids_.front();
  }
  bool process_once() override { return true; }
  bool update_outputs(slamperf_outputs&) override { return true; }

 private:
  std::vector<uint32_t> ids_;
  bool flagged_ = false;
};

}  // namespace

SLAMPERF_PLUGIN(SensorEcho, "test-sensor-echo", "1.0", "logs the sensors it was given (stereo or monocular)",
                SLAMPERF_SENSOR_BIT(SLAMPERF_SENSOR_GREY) | SLAMPERF_SENSOR_BIT_STEREO,
                SLAMPERF_SENSOR_BIT(SLAMPERF_SENSOR_GREY))
