#include "run/measurement.h"

namespace slamperf::run {
namespace {
std::vector<MeasurementProvider>& registry() {
  static std::vector<MeasurementProvider> list;  // function-local: safe in static initialisation
  return list;
}
}  // namespace

void register_measurement(const MeasurementProvider& provider) { registry().push_back(provider); }
const std::vector<MeasurementProvider>& measurement_providers() { return registry(); }

}  // namespace slamperf::run
