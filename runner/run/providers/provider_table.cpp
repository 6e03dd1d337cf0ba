#include "runner/run/providers/provider_table.h"

#include "runner/run/providers/gpio_marker_measurement.h"
#include "runner/run/providers/gpu_memory_measurement.h"
#include "runner/run/providers/papi_measurement.h"
#include "runner/run/providers/pin_measurement.h"
#include "runner/run/providers/power_measurement.h"

namespace slamperf::run {

const std::vector<MeasurementProvider>& measurement_providers() {
  static const std::vector<MeasurementProvider> table = {pin_provider(), power_provider(), papi_provider(),
                                                         gpio_marker_provider(), gpu_memory_provider()};
  return table;
}

std::vector<std::unique_ptr<Measurement>> create_measurements(const boost::program_options::variables_map& vm) {
  const auto board = BoardContext::from_options(vm);
  std::vector<std::unique_ptr<Measurement>> list;
  for (const auto& provider : measurement_providers())
    if (auto m = provider.create(vm, board)) list.push_back(std::move(m));
  return list;
}

}  // namespace slamperf::run
