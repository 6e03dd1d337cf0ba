// Test plugin: misbehaves on purpose at processed frame `at-frame` (counted from 0): crashes
// with SIGSEGV (mode=crash), hangs (mode=hang), or returns false (mode=fail). Before that it
// reports a walking pose on a planar curve (x = 0.1 k, y = 0.01 k^2 at processed frame k) and
// brackets a "work" phase.
#include <slamperf/plugin.hpp>

#include <csignal>
#include <string>
#include <unistd.h>

namespace {

class Misbehave : public slamperf::Algorithm {
 public:
  explicit Misbehave(slamperf::Host host) : Algorithm(host) {
    host.declare_string("mode", "what to do at at-frame", "crash", "crash|hang|fail");
    host.declare_int("at-frame", "processed frame (from 0) at which to misbehave", 3, 0, 1000000);
  }
  bool init(std::span<const slamperf_sensor_info> sensors) override {
    primary_ = sensors[0].id;
    mode_ = host().get_string("mode");
    at_ = host().get_int("at-frame");
    phase_ = host().add_phase("work");
    return true;
  }
  bool update_frame(const slamperf_frame& frame) override { return frame.sensor_id == primary_; }
  bool process_once() override {
    slamperf::ScopedPhase phase(host(), phase_);
    if (count_ == at_) {
      if (mode_ == "crash") std::raise(SIGSEGV);
      if (mode_ == "hang")
        for (;;) pause();
      host().log(SLAMPERF_LOG_ERROR, "deliberate failure at frame " + std::to_string(count_));
      return false;
    }
    return true;
  }
  bool update_outputs(slamperf_outputs& out) override {
    const double k = static_cast<double>(count_++);
    out.T_world_body[3] = 0.1 * k;
    out.T_world_body[7] = 0.01 * k * k;
    return true;
  }

 private:
  uint32_t primary_ = 0;
  std::string mode_;
  long long at_ = 0, count_ = 0;
  int32_t phase_ = -1;
};

}  // namespace

SLAMPERF_PLUGIN(Misbehave, "test-misbehave", "1.0", "crashes, hangs or fails on purpose",
                SLAMPERF_SENSOR_BIT(SLAMPERF_SENSOR_RGB) | SLAMPERF_SENSOR_BIT(SLAMPERF_SENSOR_DEPTH))
