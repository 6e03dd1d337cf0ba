#include "runner/run/providers/gpio_marker_measurement.h"

namespace po = boost::program_options;

namespace slamperf::run {

GpioMarkerMeasurement::GpioMarkerMeasurement(
    std::string line, std::function<std::unique_ptr<power::FrameMarker>(const power::GpioLine&)> marker_factory)
    : line_(std::move(line)), marker_factory_(std::move(marker_factory)) {}

void GpioMarkerMeasurement::begin_run(const RunInfo&) {
  const power::GpioLine line = power::parse_gpio_line(line_);
  // Requested in the parent so a wrong chip/line fails before any algorithm runs; the
  // children inherit the request (fd and handle) across fork.
  marker_ = marker_factory_ ? marker_factory_(line) : power::open_gpio_marker(line);
}

void GpioMarkerMeasurement::end_run(nlohmann::json&, nlohmann::json& manifest) {
  manifest["measurements"]["gpio_marker"] = {{"requested", line_}, {"line", marker_->description()}};
}

namespace {

void add_options(po::options_description& o) {
  o.add_options()("gpio-marker", po::value<std::string>()->value_name("CHIP:LINE"),
                  "raise this GPIO line during every frame");
}

std::unique_ptr<Measurement> create(const po::variables_map& vm, const std::shared_ptr<BoardContext>&) {
  if (!vm.count("gpio-marker")) return nullptr;
  return std::make_unique<GpioMarkerMeasurement>(vm["gpio-marker"].as<std::string>());
}

}  // namespace

MeasurementProvider gpio_marker_provider() { return {"gpio_marker", add_options, create}; }

}  // namespace slamperf::run
