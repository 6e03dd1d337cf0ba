#include "power/sensor/sensor_backend.h"

#include <algorithm>
#include <iterator>

namespace slamperf::power {

namespace {

// A new back-end is one folder under power/ plus one row here (and its fixture in
// boards/fixtures/, which the conformance test in tests/power/ requires).
constexpr SensorBackend kBackends[] = {
    {"ina231-vendor", find_ina231_vendor, publish_ina231_vendor},  // power/ina231/
    {"ina231-hwmon", find_ina231_hwmon, publish_ina231_hwmon},     // power/ina231/
    {"ina3221x-iio", find_ina3221x_iio, publish_ina3221x_iio},     // power/ina3221/
    {"ina3221-hwmon", find_ina3221_hwmon, publish_ina3221_hwmon},  // power/ina3221/
    {"powercap", find_powercap, publish_powercap},                 // power/rapl/
    {"hwmon", find_hwmon, nullptr},                                // power/hwmon/
};

}  // namespace

std::span<const SensorBackend> sensor_backends() { return kBackends; }

const SensorBackend* find_sensor_backend(std::string_view driver) {
  auto it = std::find_if(std::begin(kBackends), std::end(kBackends),
                         [&](const SensorBackend& b) { return b.driver == driver; });
  return it == std::end(kBackends) ? nullptr : it;
}

}  // namespace slamperf::power
