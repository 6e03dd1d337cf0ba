// Test plugin with a speed/accuracy trade-off in mixed parameters, for the explorer's tests
// and benchmark: each frame spins `work` microseconds (scaled by `mode` and `pyramid`), and
// the pose wobbles around the origin by an amplitude that falls as the work grows, so that a
// faster configuration has a larger trajectory error. `fail` makes a trial crash or lose track.
#include <slamperf/plugin.hpp>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <string>

namespace {

class Tradeoff : public slamperf::Algorithm {
 public:
  explicit Tradeoff(slamperf::Host host) : Algorithm(host) {
    host.declare_int("work", "microseconds of work per frame", 400, 20, 2000);
    host.declare_double("scale", "error factor, best at 1 (log-scaled range)", "3", 0.01, 100);
    host.declare_string("mode", "plain, precise (slower, better) or fast", "plain", "plain|precise|fast");
    host.declare_vector(SLAMPERF_PARAM_INT_VECTOR, "pyramid", "iterations per level", "2,2,2", 3, nullptr, true, 1, 4);
    host.declare_string("fail", "none, crash (abort in frame 2) or lost (every frame)", "none", "none|crash|lost");
  }
  bool init(std::span<const slamperf_sensor_info> sensors) override {
    primary_ = sensors.empty() ? 0 : sensors[0].id;
    const std::string mode = host().get_string("mode");
    double iterations = 0;
    for (auto v : host().get_int_vector("pyramid")) iterations += static_cast<double>(v);
    const double mode_time = mode == "precise" ? 1.5 : mode == "fast" ? 0.5 : 1.0;
    const double mode_error = mode == "precise" ? 0.6 : mode == "fast" ? 2.0 : 1.0;
    spin_us_ = static_cast<double>(host().get_int("work")) * mode_time * iterations / 6.0;
    const double log_scale = std::log10(host().get_double("scale"));
    amplitude_ = 0.1 * (400.0 / std::max(spin_us_, 1.0)) * mode_error * (1 + log_scale * log_scale);
    fail_ = host().get_string("fail");
    return true;
  }
  bool update_frame(const slamperf_frame& frame) override {
    timestamp_ = frame.timestamp_ns;
    return frame.sensor_id == primary_;
  }
  bool process_once() override {
    if (fail_ == "crash" && frame_ == 2) std::abort();
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double, std::micro>(spin_us_);
    while (std::chrono::steady_clock::now() < until) {
    }
    return true;
  }
  bool update_outputs(slamperf_outputs& out) override {
    const double a = amplitude_;
    const int k = frame_++;
    for (int i = 0; i < 16; ++i) out.T_world_body[i] = i % 5 == 0 ? 1 : 0;
    out.T_world_body[3] = k % 2 ? a : -a;
    out.T_world_body[7] = (k / 2) % 2 ? a : -a;
    out.T_world_body[11] = (k / 4) % 2 ? a : -a;
    out.timestamp_ns = timestamp_;
    out.tracking_status = fail_ == "lost" ? SLAMPERF_TRACKING_LOST : SLAMPERF_TRACKING_OK;
    return true;
  }

 private:
  uint32_t primary_ = 0;
  int64_t timestamp_ = 0;
  int frame_ = 0;
  double spin_us_ = 0, amplitude_ = 0;
  std::string fail_;
};

}  // namespace

SLAMPERF_PLUGIN(Tradeoff, "test-tradeoff", "1.0", "trades speed for accuracy (explorer tests)",
                SLAMPERF_SENSOR_BIT(SLAMPERF_SENSOR_RGB) | SLAMPERF_SENSOR_BIT(SLAMPERF_SENSOR_DEPTH))
