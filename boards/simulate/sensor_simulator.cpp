#include "boards/simulate/sensor_simulator.h"

#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "power/sampler/power_sampler.h"
#include "power/sensor/discovery.h"
#include "power/sysfs/sysfs_file.h"
#include "runner/common/error.h"

namespace slamperf::boards {

namespace fs = std::filesystem;

namespace {

// Busy and total jiffies, of the machine or of one process (utime+stime vs wall ticks).
struct CpuClock {
  int pid = 0;
  double busy = 0, total = 0;
  static CpuClock now(int pid) {
    CpuClock c;
    c.pid = pid;
    if (pid == 0) {
      std::ifstream in("/proc/stat");
      std::string cpu;
      double v[8] = {};
      in >> cpu;
      for (double& x : v) in >> x;
      // user nice system idle iowait irq softirq steal
      c.total = v[0] + v[1] + v[2] + v[3] + v[4] + v[5] + v[6] + v[7];
      c.busy = c.total - v[3] - v[4];
    } else {
      std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
      std::string line;
      std::getline(in, line);
      auto close = line.rfind(')');
      std::istringstream rest(close == std::string::npos ? "" : line.substr(close + 2));
      std::string field;
      double utime = 0, stime = 0;
      for (int i = 3; rest >> field; ++i) {
        if (i == 14) utime = std::stod(field);
        if (i == 15) { stime = std::stod(field); break; }
      }
      c.busy = utime + stime;
      c.total = static_cast<double>(power::monotonic_ns()) * 1e-9 * static_cast<double>(sysconf(_SC_CLK_TCK));
    }
    return c;
  }
  static double load_between(const CpuClock& a, const CpuClock& b) {
    const double dt = b.total - a.total;
    return dt > 0 ? std::clamp((b.busy - a.busy) / dt, 0.0, 1.0) : 0.0;
  }
};

struct SimulatedRail {
  power::RailSensor sensor;
  const power::SensorBackend* backend = nullptr;
  fs::path dir;
  std::string channel;  // "" or the INA3221 channel number
  double idle_W = 0, max_W = 0;
  double volts = 5.0;
  int64_t period_ns = 0;
  int64_t next_ns = 0;
  int64_t last_ns = 0;
  CpuClock last;
  double energy_uj = 0, range_uj = 0;
};

void publish(SimulatedRail& r, double watts, double seconds) {
  r.energy_uj += watts * seconds * 1e6;
  if (r.range_uj > 0) r.energy_uj = std::fmod(r.energy_uj, r.range_uj);
  if (r.backend->publish) r.backend->publish(r.dir, r.channel, {r.volts, watts, r.energy_uj});
}

}  // namespace

SimulatorStats run_simulator(const BoardProfile& profile, const SimulatorOptions& options,
                             const std::atomic<bool>& stop) {
  if (!fs::is_directory(options.root))
    throw UserError("--root " + options.root.string() + ": not a directory (copy a tree from boards/fixtures first)");
  auto found = power::discover_sensors(options.root, profile.sensor_rules(), false);
  if (found.sensors.empty())
    throw UserError("--root " + options.root.string() + ": no sensor of board " + profile.name +
                    " in this tree (use a boards/fixtures tree of that board)");
  std::vector<SimulatedRail> rails;
  const int64_t start = power::monotonic_ns();
  for (auto& s : found.sensors) {
    SimulatedRail r;
    std::string loc = s.location;
    auto ch = loc.find(" channel ");
    if (ch != std::string::npos) {
      r.channel = loc.substr(ch + 9);
      loc = loc.substr(0, ch);
    }
    r.dir = power::under_root(options.root, loc);
    for (const auto& spec : profile.rails)
      if (spec.name == s.rail) {
        r.idle_W = spec.sim_idle_W;
        r.max_W = spec.sim_max_W;
      }
    if (r.max_W == 0) r.idle_W = 2.0, r.max_W = 15.0;  // discovered (RAPL) rails
    if (s.driver.rfind("ina231", 0) == 0) r.volts = 1.1;
    if (auto range = power::read_number(r.dir / "max_energy_range_uj")) r.range_uj = *range;
    if (auto e = power::read_number(r.dir / "energy_uj")) r.energy_uj = *e;
    r.period_ns = static_cast<int64_t>(std::max(s.period_s, 0.001) * 1e9);
    r.next_ns = start + r.period_ns;
    r.last_ns = start;
    // Keep the tree's own bus voltage, so V x I readers see the board's numbers.
    for (const char* f : {"sensor_V", "in1_input"})
      if (auto v = power::read_number(r.dir / f); v && *v > 0) r.volts = std::string(f) == "sensor_V" ? *v : *v / 1000;
    if (!r.channel.empty())
      for (const std::string& f : {"in_voltage" + r.channel + "_input", "in" + r.channel + "_input"})
        if (auto v = power::read_number(r.dir / f); v && *v > 0) r.volts = *v / 1000;
    r.backend = power::find_sensor_backend(s.driver);
    r.last = CpuClock::now(options.pid);
    r.sensor = std::move(s);
    rails.push_back(std::move(r));
  }
  SimulatorStats stats;
  stats.sensors = rails.size();
  const int64_t end = options.duration_s > 0 ? start + static_cast<int64_t>(options.duration_s * 1e9)
                                             : INT64_MAX;
  while (!stop.load()) {
    int64_t due = INT64_MAX;
    for (const auto& r : rails) due = std::min(due, r.next_ns);
    if (due > end) break;
    timespec ts{static_cast<time_t>(due / 1'000'000'000), static_cast<long>(due % 1'000'000'000)};
    clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr);
    const int64_t now = power::monotonic_ns();
    for (auto& r : rails) {
      if (r.next_ns > now) continue;
      CpuClock c = CpuClock::now(options.pid);
      const double load = options.fixed_load >= 0 ? options.fixed_load : CpuClock::load_between(r.last, c);
      r.last = c;
      // Counters integrate over the time that really passed (wake-ups can be late).
      publish(r, r.idle_W + (r.max_W - r.idle_W) * load, static_cast<double>(now - r.last_ns) * 1e-9);
      r.last_ns = now;
      r.next_ns += r.period_ns;
      if (r.next_ns <= now) r.next_ns = now + r.period_ns;
      ++stats.updates;
    }
  }
  return stats;
}

}  // namespace slamperf::boards
