// Test plugin with a known heap profile: keeps `keep-bytes` per processed frame (live heap
// grows by that much each frame) and allocates `temp-bytes` transiently (the frame's peak).
#include <slamperf/plugin.hpp>

#include <cstring>
#include <memory>
#include <vector>

namespace {

class Alloc : public slamperf::Algorithm {
 public:
  explicit Alloc(slamperf::Host host) : Algorithm(host) {
    host.declare_int("keep-bytes", "bytes kept per frame", 1 << 20, 0, 1 << 30);
    host.declare_int("temp-bytes", "bytes allocated and freed within a frame", 4 << 20, 0, 1 << 30);
  }
  bool init(std::span<const slamperf_sensor_info> sensors) override {
    primary_ = sensors[0].id;
    keep_ = static_cast<size_t>(host().get_int("keep-bytes"));
    temp_ = static_cast<size_t>(host().get_int("temp-bytes"));
    kept_.reserve(100000);
    return true;
  }
  bool update_frame(const slamperf_frame& frame) override { return frame.sensor_id == primary_; }
  bool process_once() override {
    std::unique_ptr<char[]> temp(new char[temp_]);
    std::memset(temp.get(), 1, temp_);
    kept_.emplace_back(new char[keep_]);
    std::memset(kept_.back().get(), 2, keep_);
    return temp[temp_ / 2] == 1;
  }
  bool update_outputs(slamperf_outputs&) override { return true; }

 private:
  uint32_t primary_ = 0;
  size_t keep_ = 0, temp_ = 0;
  std::vector<std::unique_ptr<char[]>> kept_;
};

}  // namespace

SLAMPERF_PLUGIN(Alloc, "test-alloc", "1.0", "allocates a known amount per frame",
                SLAMPERF_SENSOR_BIT(SLAMPERF_SENSOR_RGB) | SLAMPERF_SENSOR_BIT(SLAMPERF_SENSOR_DEPTH))
