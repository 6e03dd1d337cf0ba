// A minimal slamperf plugin written as a C++ class with <slamperf/plugin.hpp>: it reports the
// identity pose and counts depth frames, proving the helper works out of tree.
#include <slamperf/plugin.hpp>

class CountFrames final : public slamperf::Algorithm {
 public:
  explicit CountFrames(slamperf::Host h) : Algorithm(h) {
    h.declare_int("every", "process every n-th depth frame", 1, 1, 100);
  }
  bool init(std::span<const slamperf_sensor_info> sensors) override {
    for (const auto& s : sensors)
      if (s.type == SLAMPERF_SENSOR_DEPTH) depth_id_ = s.id;
    every_ = host().get_int("every");
    return true;
  }
  bool update_frame(const slamperf_frame& f) override {
    if (f.sensor_id != depth_id_) return false;
    t_ns_ = f.timestamp_ns;
    return (seen_++ % every_) == 0;
  }
  bool process_once() override { return true; }
  bool update_outputs(slamperf_outputs& out) override {
    out.timestamp_ns = t_ns_;
    out.tracking_status = SLAMPERF_TRACKING_OK;
    return true;
  }

 private:
  uint32_t depth_id_ = 0;
  long long every_ = 1, seen_ = 0;
  int64_t t_ns_ = 0;
};

SLAMPERF_PLUGIN(CountFrames, "oot-cxx-plugin", "1.0", "out-of-tree C++ plugin",
                SLAMPERF_SENSOR_BIT(SLAMPERF_SENSOR_DEPTH))
