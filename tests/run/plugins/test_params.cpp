// Test plugin declaring one parameter of every type; init logs the values it received
// (info level) so tests can check what reached the plugin.
#include <slamperf/plugin.hpp>

#include <sstream>

namespace {

template <class T>
std::string join(const std::vector<T>& v) {
  std::ostringstream s;
  for (size_t i = 0; i < v.size(); ++i) s << (i ? "," : "") << v[i];
  return s.str();
}

class Params : public slamperf::Algorithm {
 public:
  explicit Params(slamperf::Host host) : Algorithm(host) {
    host.declare_bool("flag", "a boolean", false);
    host.declare_int("count", "an int in [1, 10]", 5, 1, 10);
    host.declare_int("level", "an int from a choice list", 2, 0, 100, "1|2|4|8");
    host.declare_double("ratio", "a float in [0, 1]", "0.5", 0, 1, nullptr, SLAMPERF_PARAM_FLOAT);
    host.declare_double("scale", "a double in [-100, 100]", "1.5", -100, 100);
    host.declare_string("method", "a string choice", "fast", "fast|accurate");
    host.declare_string("label", "any string", "none");
    host.declare_vector(SLAMPERF_PARAM_INT_VECTOR, "pyramid", "int vector of 3", "10,5,4", 3,
                        nullptr, true, 0, 100);
    host.declare_vector(SLAMPERF_PARAM_DOUBLE_VECTOR, "volume", "double vector of 3, broadcast",
                        "8", 3);
    host.declare_vector(SLAMPERF_PARAM_STRING_VECTOR, "tags", "string vector", "a,b", 0);
  }
  bool init(std::span<const slamperf_sensor_info> sensors) override {
    primary_ = sensors[0].id;
    std::ostringstream s;
    s << "flag=" << host().get_bool("flag") << " count=" << host().get_int("count")
      << " level=" << host().get_int("level") << " ratio=" << host().get_double("ratio")
      << " scale=" << host().get_double("scale") << " method=" << host().get_string("method")
      << " label=" << host().get_string("label") << " pyramid=" << join(host().get_int_vector("pyramid"))
      << " volume=" << join(host().get_double_vector("volume"));
    host().log(SLAMPERF_LOG_INFO, s.str());
    return true;
  }
  bool update_frame(const slamperf_frame& frame) override { return frame.sensor_id == primary_; }
  bool process_once() override { return true; }
  bool update_outputs(slamperf_outputs&) override { return true; }

 private:
  uint32_t primary_ = 0;
};

}  // namespace

SLAMPERF_PLUGIN(Params, "test-params", "1.0", "declares every parameter type",
                SLAMPERF_SENSOR_BIT(SLAMPERF_SENSOR_RGB) | SLAMPERF_SENSOR_BIT(SLAMPERF_SENSOR_DEPTH))
