// Test plugin: does nothing (identity pose, tracking ok). Processes on every frame of its
// first sensor. Used for harness-overhead measurements and for the runner's own tests.
#include <slamperf/plugin.hpp>

namespace {

class Noop : public slamperf::Algorithm {
 public:
  explicit Noop(slamperf::Host host) : Algorithm(host) {}
  bool init(std::span<const slamperf_sensor_info> sensors) override {
    primary_ = sensors.empty() ? 0 : sensors[0].id;
    return true;
  }
  bool update_frame(const slamperf_frame& frame) override { return frame.sensor_id == primary_; }
  bool process_once() override { return true; }
  bool update_outputs(slamperf_outputs&) override { return true; }

 private:
  uint32_t primary_ = 0;
};

}  // namespace

SLAMPERF_PLUGIN(Noop, "test-noop", "1.0", "does nothing (runner tests and harness overhead)",
                SLAMPERF_SENSOR_BIT(SLAMPERF_SENSOR_RGB) | SLAMPERF_SENSOR_BIT(SLAMPERF_SENSOR_DEPTH),
                SLAMPERF_SENSOR_BIT(SLAMPERF_SENSOR_RGB), SLAMPERF_SENSOR_BIT(SLAMPERF_SENSOR_GREY))
