// `slamperf boards`: list the board profiles; `boards detect` identifies this board (or a
// sysfs tree); `boards simulate` keeps a fixture tree's sensors changing for demos and tests.
#include <boost/program_options.hpp>

#include <csignal>
#include <cstdio>

#include "boards/detect/board_detect.h"
#include "boards/profile/board_profile.h"
#include "boards/simulate/sensor_simulator.h"
#include "runner/cli/command_registry.h"
#include "runner/common/error.h"

namespace po = boost::program_options;

namespace {

using slamperf::UsageError;
using namespace slamperf::boards;

int list_profiles(slamperf::cli::Invocation& command) {
  command.usage("[list]");
  if (!command.parse()) return 0;
  std::printf("%-18s %-9s %-6s %s\n", "board", "clusters", "rails", "description");
  for (const auto& p : builtin_profiles()) {
    std::string clusters;
    for (const auto& c : p.clusters) clusters += (clusters.empty() ? "" : "+") + std::to_string(c.cpus.size());
    std::printf("%-18s %-9s %-6s %s\n", p.name.c_str(), clusters.empty() ? "hwloc" : clusters.c_str(),
                p.rails.empty() ? (p.discover.empty() ? "0" : "auto") : std::to_string(p.rails.size()).c_str(),
                p.description.c_str());
  }
  return 0;
}

std::string khz(long v) { return v < 0 ? "?" : std::to_string(v / 1000) + " MHz"; }

int detect(slamperf::cli::Invocation& command) {
  command.usage("[--sysfs-root DIR] [--board NAME]");
  command.add_options()
      ("sysfs-root", po::value<std::string>()->default_value("/"), "root of /sys and /proc (a fixture tree in tests)")
      ("board", po::value<std::string>()->default_value("auto"), "check a named profile instead of detecting");
  if (!command.parse()) return 0;
  const auto& vm = command.vm();
  const auto d = detect_board(vm["sysfs-root"].as<std::string>(), vm["board"].as<std::string>());
  std::printf("board: %s (%s)\n", d.profile->name.c_str(), d.profile->description.c_str());
  std::printf("model: %s\n", d.model.empty() ? "(no device tree)" : d.model.c_str());
  std::printf("why: %s\n", d.reason.c_str());
  std::printf("clusters:\n");
  if (d.profile->clusters.empty()) std::printf("  (from hwloc at run time)\n");
  for (const auto& c : d.profile->clusters) {
    std::string gov = "?", freq;
    for (const auto& s : d.cpus)
      if (!c.cpus.empty() && s.cpu == c.cpus.front()) {
        gov = s.governor.empty() ? "(no cpufreq)" : s.governor;
        freq = khz(s.cur_khz) + " (" + khz(s.min_khz) + " .. " + khz(s.max_khz) + ")";
      }
    std::printf("  %-8s cpus %-6s %-13s governor %s %s\n", c.name.c_str(), format_cpu_list(c.cpus).c_str(),
                c.core.c_str(), gov.c_str(), freq.c_str());
  }
  std::printf("cpus:");
  if (d.cpus.empty()) std::printf(" (none under this root)");
  std::printf("\n");
  for (const auto& s : d.cpus)
    if (!s.governor.empty() || s.capacity >= 0)
      std::printf("  cpu%-3d %-12s cur %-10s max %-10s capacity %s\n", s.cpu, s.governor.c_str(),
                  khz(s.cur_khz).c_str(), khz(s.max_khz).c_str(),
                  s.capacity < 0 ? "?" : std::to_string(s.capacity).c_str());
  std::printf("rails found: %zu\n", d.sensors.sensors.size());
  for (const auto& s : d.sensors.sensors)
    std::printf("  %-16s %-14s period %8.4f s  %s%s\n", s.rail.c_str(), s.driver.c_str(), s.period_s,
                s.location.c_str(), s.parent.empty() ? "" : ("  (part of " + s.parent + ")").c_str());
  for (const auto& m : d.sensors.missing) std::printf("  missing %s\n", m.c_str());
  std::vector<std::string> missing_scope;
  auto scope = scope_indices(*d.profile, d.sensors.sensors, &missing_scope);
  std::string names;
  for (size_t i : scope) names += (names.empty() ? "" : " + ") + d.sensors.sensors[i].rail;
  std::printf("total energy scope: %s%s\n", names.empty() ? "(none)" : names.c_str(),
              d.profile->scope_note.empty() ? "" : ("  -- " + d.profile->scope_note).c_str());
  for (const auto& t : d.temperatures) std::printf("temperature: %-14s %.1f C\n", t.zone.c_str(), t.celsius);
  return 0;
}

std::atomic<bool> g_stop{false};
void on_signal(int) { g_stop = true; }

int simulate(slamperf::cli::Invocation& command) {
  command.usage("--board NAME --root DIR [options]");
  command.add_options()
      ("board", po::value<std::string>()->required(), "board profile whose sensors to animate")
      ("root", po::value<std::string>()->required(), "a sysfs tree (copy of boards/fixtures/<tree>)")
      ("duration", po::value<double>()->default_value(0), "seconds to run (0: until SIGINT/SIGTERM)")
      ("pid", po::value<int>()->default_value(0), "follow this process's CPU load (0: whole machine)")
      ("load", po::value<double>()->default_value(-1), "fixed load 0..1 instead of measuring");
  if (!command.parse()) return 0;
  const auto& vm = command.vm();
  SimulatorOptions o;
  o.root = vm["root"].as<std::string>();
  o.duration_s = vm["duration"].as<double>();
  o.pid = vm["pid"].as<int>();
  o.fixed_load = vm["load"].as<double>();
  if (o.duration_s < 0) throw UsageError("--duration must be >= 0");
  if (o.fixed_load > 1) throw UsageError("--load must be within 0..1 (or -1 to measure)");
  const auto& profile = find_profile(vm["board"].as<std::string>());
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  auto stats = run_simulator(profile, o, g_stop);
  std::printf("simulated %zu sensors, %zu updates\n", stats.sensors, stats.updates);
  return 0;
}

}  // namespace

SLAMPERF_COMMAND_GROUP("boards", "list board profiles, detect this board, simulate a board's sensors", list_profiles,
                       {"list", "list the board profiles (the default)", list_profiles},
                       {"detect", "identify this board (or a sysfs tree): clusters, rails, temperatures", detect},
                       {"simulate", "keep a fixture tree's sensors changing, for demos and tests", simulate});
