// Test plugin: tracks (identity pose) until frame `lost-from`, then reports every later frame
// as LOST, like an algorithm whose volume no longer holds the scene.
#include <slamperf/plugin.hpp>

namespace {

class Lost : public slamperf::Algorithm {
 public:
  explicit Lost(slamperf::Host host) : Algorithm(host) {
    host.declare_int("lost-from", "first processed frame (from 0) reported as lost", 1, 0, 1000000);
  }
  bool init(std::span<const slamperf_sensor_info> sensors) override {
    primary_ = sensors.empty() ? 0 : sensors[0].id;
    lost_from_ = host().get_int("lost-from");
    return true;
  }
  bool update_frame(const slamperf_frame& frame) override { return frame.sensor_id == primary_; }
  bool process_once() override { return true; }
  bool update_outputs(slamperf_outputs& out) override {
    out.tracking_status = processed_++ >= lost_from_ ? SLAMPERF_TRACKING_LOST : SLAMPERF_TRACKING_OK;
    return true;
  }

 private:
  uint32_t primary_ = 0;
  long long lost_from_ = 1, processed_ = 0;
};

}  // namespace

SLAMPERF_PLUGIN(Lost, "test-lost", "1.0", "reports tracking lost from a given frame on",
                SLAMPERF_SENSOR_BIT(SLAMPERF_SENSOR_RGB) | SLAMPERF_SENSOR_BIT(SLAMPERF_SENSOR_DEPTH))
