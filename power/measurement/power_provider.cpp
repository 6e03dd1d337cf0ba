// Registers the "power" measurement with `slamperf run` and parses its options.
#include <boost/program_options.hpp>

#include <sstream>

#include "common/error.h"
#include "measurement/board_measurement.h"

namespace po = boost::program_options;

namespace {

void add_options(po::options_description& o) {
  o.add_options()
      ("board", po::value<std::string>()->value_name("auto|NAME"), "board profile (slamperf boards); default auto")
      ("power", po::bool_switch(), "sample the board's power rails and report energy per frame")
      ("power-rate", po::value<double>()->value_name("HZ"), "sampler rate (default: 4x the fastest sensor, 20..1000 Hz)")
      ("idle-baseline", po::value<double>()->value_name("SECONDS"), "idle measurement before and after the run (default 10)")
      ("papi", po::value<std::string>()->value_name("EVENT,..."), "PAPI counters per frame, e.g. PAPI_TOT_CYC,PAPI_TOT_INS")
      ("gpio-marker", po::value<std::string>()->value_name("CHIP:LINE"), "raise this GPIO line during every frame")
      ("sysfs-root", po::value<std::string>()->value_name("DIR"), "root of /sys and /proc (default /; a fixture tree in tests)")
      ("pin", po::value<std::string>()->value_name("big|little|all|cpus:LIST"), "bind each algorithm's process to these CPUs");
}

std::unique_ptr<slamperf::run::Measurement> create(const po::variables_map& vm) {
  using slamperf::UsageError;
  const bool power = vm.count("power") && vm["power"].as<bool>();
  const bool any = power || vm.count("board") || vm.count("papi") || vm.count("gpio-marker") || vm.count("pin") ||
                   vm.count("sysfs-root");
  if (!power && (vm.count("power-rate") || vm.count("idle-baseline")))
    throw UsageError(std::string(vm.count("power-rate") ? "--power-rate" : "--idle-baseline") + " needs --power");
  if (!any) return nullptr;
  slamperf::power::BoardMeasurementOptions o;
  o.power = power;
  if (vm.count("board")) o.board = vm["board"].as<std::string>();
  if (vm.count("sysfs-root")) o.sysfs_root = vm["sysfs-root"].as<std::string>();
  if (vm.count("power-rate")) {
    o.rate_hz = vm["power-rate"].as<double>();
    if (!(o.rate_hz > 0 && o.rate_hz <= 10000)) throw UsageError("--power-rate must be within (0, 10000] Hz");
  }
  if (vm.count("idle-baseline")) {
    o.idle_baseline_s = vm["idle-baseline"].as<double>();
    if (!(o.idle_baseline_s >= 0 && o.idle_baseline_s <= 600)) throw UsageError("--idle-baseline must be within 0..600 s");
  }
  if (vm.count("papi")) {
    std::stringstream list(vm["papi"].as<std::string>());
    std::string event;
    while (std::getline(list, event, ','))
      if (!event.empty()) o.papi_events.push_back(event);
    if (o.papi_events.empty()) throw UsageError("--papi: no event given (e.g. --papi PAPI_TOT_CYC,PAPI_TOT_INS)");
  }
  if (vm.count("gpio-marker")) o.gpio_marker = vm["gpio-marker"].as<std::string>();
  if (vm.count("pin")) {
    o.pin = vm["pin"].as<std::string>();
    slamperf::power::parse_pin(*o.pin);  // bad syntax is a usage error before anything runs
  }
  return std::make_unique<slamperf::power::BoardMeasurement>(std::move(o));
}

}  // namespace

SLAMPERF_MEASUREMENT((slamperf::run::MeasurementProvider{"power", add_options, create}));
