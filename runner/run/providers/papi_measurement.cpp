#include "runner/run/providers/papi_measurement.h"

#include <cstdio>
#include <sstream>

#include "runner/common/error.h"

namespace po = boost::program_options;

namespace slamperf::run {

PapiMeasurement::PapiMeasurement(std::vector<std::string> events,
                                 std::function<std::unique_ptr<power::PapiApi>()> papi_factory)
    : events_(std::move(events)), papi_factory_(std::move(papi_factory)) {}

std::vector<std::string> PapiMeasurement::frame_columns() const {
  std::vector<std::string> cols;
  for (const auto& e : events_) cols.push_back("papi_" + e);
  return cols;
}

void PapiMeasurement::child_setup(const std::string&) {
  auto api = papi_factory_ ? papi_factory_() : power::make_system_papi();
  counters_ = std::make_unique<power::FrameCounters>(std::move(api), events_);
  counters_->setup();
  for (const auto& w : counters_->warnings())
    std::fprintf(stderr, "slamperf run: papi: warning: %s; the run continues without it\n", w.c_str());
}

void PapiMeasurement::child_frame_begin() { counters_->frame_begin(); }

void PapiMeasurement::child_frame_end(std::span<int64_t> values) { counters_->frame_end(values); }

nlohmann::json PapiMeasurement::child_report() const {
  if (!counters_) return nlohmann::json::object();
  return {{"events", counters_->events()}, {"counting", counters_->counting()}, {"warnings", counters_->warnings()},
          {"perf_event_paranoid", counters_->paranoid_level()}};
}

namespace {

void add_options(po::options_description& o) {
  o.add_options()("papi", po::value<std::string>()->value_name("EVENT,..."),
                  "PAPI counters per frame, e.g. PAPI_TOT_CYC,PAPI_TOT_INS");
}

std::unique_ptr<Measurement> create(const po::variables_map& vm, const std::shared_ptr<BoardContext>&) {
  if (!vm.count("papi")) return nullptr;
  std::vector<std::string> events;
  std::stringstream list(vm["papi"].as<std::string>());
  std::string event;
  while (std::getline(list, event, ','))
    if (!event.empty()) events.push_back(event);
  if (events.empty()) throw UsageError("--papi: no event given (e.g. --papi PAPI_TOT_CYC,PAPI_TOT_INS)");
  return std::make_unique<PapiMeasurement>(std::move(events));
}

}  // namespace

MeasurementProvider papi_provider() { return {"papi", add_options, create}; }

}  // namespace slamperf::run
