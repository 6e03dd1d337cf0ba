#include "runner/run/providers/pin_measurement.h"

#include <cstdio>

namespace po = boost::program_options;

namespace slamperf::run {

PinMeasurement::PinMeasurement(std::string request, std::shared_ptr<BoardContext> board,
                               std::filesystem::path topology_xml)
    : request_(std::move(request)), board_(std::move(board)), topology_xml_(std::move(topology_xml)) {}

void PinMeasurement::begin_run(const RunInfo&) {
  const auto& profile = *board_->resolve().profile;
  topology_ = topology_xml_.empty() ? power::CpuTopology::load_system() : power::CpuTopology::load_xml(topology_xml_);
  std::vector<std::pair<std::string, std::vector<int>>> clusters;
  for (const auto& c : profile.clusters) clusters.emplace_back(c.name, c.cpus);
  choice_ = power::choose_cpus(*topology_, power::parse_pin(request_), clusters, profile.name);
  board_->set_runner_cpus(choice_->others);
}

void PinMeasurement::child_setup(const std::string&) {
  bind_error_ = topology_->bind_process(choice_->cpus);
  bound_ = topology_->current_binding();
  if (!bind_error_.empty()) std::fprintf(stderr, "slamperf run: pin: warning: %s; running unpinned\n", bind_error_.c_str());
}

nlohmann::json PinMeasurement::child_report() const {
  return {{"requested", request_}, {"cpus", choice_->cpus}, {"source", choice_->source}, {"bound_cpus", bound_},
          {"error", bind_error_.empty() ? nlohmann::json(nullptr) : nlohmann::json(bind_error_)}};
}

void PinMeasurement::end_run(nlohmann::json&, nlohmann::json& manifest) {
  manifest["measurements"]["pin"] = {{"requested", request_}, {"algorithm_cpus", choice_->cpus},
                                     {"source", choice_->source}, {"runner_cpus", choice_->others}};
  board_->record(manifest);
}

namespace {

void add_options(po::options_description& o) {
  o.add_options()("pin", po::value<std::string>()->value_name("big|little|all|cpus:LIST"),
                  "bind each algorithm's process to these CPUs");
}

std::unique_ptr<Measurement> create(const po::variables_map& vm, const std::shared_ptr<BoardContext>& board) {
  if (!vm.count("pin")) return nullptr;
  const auto request = vm["pin"].as<std::string>();
  power::parse_pin(request);  // bad syntax is a usage error before anything runs
  return std::make_unique<PinMeasurement>(request, board);
}

}  // namespace

MeasurementProvider pin_provider() { return {"pin", add_options, create}; }

}  // namespace slamperf::run
