// `slamperf power import <trace.csv> --run <outdir>`: energy per frame from an external
// meter's trace, aligned by the GPIO marker edges the run drove (--gpio-marker).
#include <boost/program_options.hpp>

#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>
#include <nlohmann/json.hpp>

#include "power/gpio/trace_import.h"
#include "runner/cli/command_registry.h"
#include "runner/common/checked_file.h"
#include "runner/common/error.h"

namespace po = boost::program_options;
namespace fs = std::filesystem;

namespace {

int import_trace(slamperf::cli::Invocation& command) {
  command.usage("<trace.csv> --run <outdir>");
  command.about("Attributes an external meter's trace to the frames of a run made with --gpio-marker.");
  command.add_options()
      ("run", po::value<std::string>()->required(), "output directory of a `slamperf run --gpio-marker ...`");
  command.positional("trace", po::value<std::string>()->required(),
                     "meter trace CSV (time, power or current+voltage, marker)");
  if (!command.parse()) return 0;
  const auto& vm = command.vm();
  const fs::path trace_path = vm["trace"].as<std::string>();
  const fs::path run = vm["run"].as<std::string>();
  const auto trace = slamperf::power::read_meter_trace(trace_path);
  const auto frames = slamperf::power::read_run_frames(run / "frames.csv");
  const auto r = slamperf::power::attribute_trace(trace, frames, trace_path.string());

  const fs::path csv = run / "external_energy.csv";
  std::ostringstream out;
  out << "algorithm,frame,begin_ns,end_ns,energy_external_j\n";
  char buf[64];
  std::map<std::string, std::pair<double, size_t>> per_algorithm;
  std::vector<std::string> order;
  for (size_t k = 0; k < frames.size(); ++k) {
    std::snprintf(buf, sizeof buf, "%.9g", r.frame_joules[k]);
    out << frames[k].algorithm << ',' << frames[k].frame << ',' << frames[k].begin_ns << ','
        << frames[k].end_ns << ',' << buf << '\n';
    if (!per_algorithm.count(frames[k].algorithm)) order.push_back(frames[k].algorithm);
    auto& [joules, n] = per_algorithm[frames[k].algorithm];
    joules += r.frame_joules[k];
    ++n;
  }
  slamperf::write_file_atomic(csv, out.str());
  nlohmann::json j;
  j["source"] = "external meter trace " + trace_path.string();
  j["alignment"] = {{"edges", r.edges}, {"offset_s", r.offset_s}, {"drift_ppm", (r.scale - 1) * 1e6},
                    {"residual_rms_s", r.residual_rms_s}};
  for (const auto& name : order) {
    const auto& [joules, n] = per_algorithm[name];
    j["algorithms"][name] = {{"J_total", joules}, {"J_per_frame_mean", joules / static_cast<double>(n)}, {"frames", n}};
  }
  slamperf::write_file_atomic(run / "external_energy.json", j.dump(2) + '\n');
  std::printf("aligned %zu marker edges: offset %.6f s, drift %.1f ppm, residual %.1f us\n", r.edges,
              r.offset_s, (r.scale - 1) * 1e6, r.residual_rms_s * 1e6);
  for (const auto& name : order) {
    const auto& [joules, n] = per_algorithm[name];
    std::printf("%-16s %zu frames  %.6f J total  %.6f J/frame\n", name.c_str(), n, joules,
                joules / static_cast<double>(n));
  }
  std::printf("wrote %s and external_energy.json\n", csv.string().c_str());
  return 0;
}

}  // namespace

SLAMPERF_COMMAND_GROUP("power", "attribute an external power meter's trace to a run's frames", nullptr,
                       {"import", "energy per frame from an external meter's trace (power import)", import_trace});
