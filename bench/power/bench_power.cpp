// bench_power: what the power sampler costs. Over a copy of the XU3 mainline fixture (four
// INA231 hwmon files) it runs the sampler at 1 kHz and reports the achieved sweep rate and the
// sampler thread's CPU time as a share of one core, against a baseline measured in the same
// run: a thread on the same 1 kHz timer that reads nothing. Goal: >= 1 kHz sustained with
// <= 2 % of one core.
//
//   bench_power [--seconds S] [--rate HZ] [--fixture DIR]
#include <time.h>
#include <pthread.h>
#include <sched.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <thread>

#include "power/sampler/power_sampler.h"
#include "power/sensor/discovery.h"

namespace fs = std::filesystem;
using namespace slamperf::power;

namespace {

int64_t thread_cpu_ns() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

// The same absolute-deadline sleep loop as the sampler, with no reads: the cost of waking up.
double timer_only_cpu_percent(double rate_hz, double seconds, double* achieved) {
  std::atomic<int64_t> cpu{0};
  std::atomic<uint64_t> ticks{0};
  const int64_t start = monotonic_ns();
  std::thread t([&] {
    sched_param param{};
    param.sched_priority = 1;
    pthread_setschedparam(pthread_self(), SCHED_FIFO, &param);  // as the sampler does
    const auto interval = static_cast<int64_t>(1e9 / rate_hz);
    int64_t next = monotonic_ns();
    const int64_t end = next + static_cast<int64_t>(seconds * 1e9);
    while (next < end) {
      ticks.fetch_add(1);
      next += interval;
      const int64_t now = monotonic_ns();
      if (next < now - interval) next = now;  // the sampler's policy: skip, do not burst
      timespec ts{static_cast<time_t>(next / 1'000'000'000), static_cast<long>(next % 1'000'000'000)};
      clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr);
    }
    cpu = thread_cpu_ns();
  });
  t.join();
  const double wall = static_cast<double>(monotonic_ns() - start) * 1e-9;
  *achieved = static_cast<double>(ticks.load()) / wall;
  return 100.0 * static_cast<double>(cpu.load()) * 1e-9 / wall;
}

}  // namespace

int main(int argc, char** argv) {
  double seconds = 5, rate = 1000;
  fs::path fixture = fs::path(SLAMPERF_SOURCE_DIR) / "boards/fixtures/odroid-xu3-mainline";
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--seconds" && i + 1 < argc) seconds = std::atof(argv[++i]);
    else if (a == "--rate" && i + 1 < argc) rate = std::atof(argv[++i]);
    else if (a == "--fixture" && i + 1 < argc) fixture = argv[++i];
    else {
      std::fprintf(stderr, "usage: bench_power [--seconds S] [--rate HZ] [--fixture DIR]\n");
      return 2;
    }
  }
  if (!fs::is_directory(fixture)) {
    std::fprintf(stderr, "bench_power: --fixture %s: not a directory\n", fixture.c_str());
    return 1;
  }
  const fs::path root = fs::temp_directory_path() / ("bench_power_" + std::to_string(::getpid()));
  fs::copy(fixture, root, fs::copy_options::recursive);
  std::vector<SensorRule> rules;
  for (auto [rail, addr] : {std::pair{"A15", 0x40}, {"MEM", 0x41}, {"GPU", 0x44}, {"A7", 0x45}}) {
    rules.push_back({rail, "ina231-vendor", addr, "", "", 0});
    rules.push_back({rail, "ina231-hwmon", addr, "", "", 0});
  }
  auto found = discover_sensors(root, rules);
  if (found.sensors.size() != 4) {
    std::fprintf(stderr, "bench_power: expected 4 INA231 rails under %s, found %zu\n", fixture.c_str(),
                 found.sensors.size());
    return 1;
  }
  double base_rate = 0;
  const double base_cpu = timer_only_cpu_percent(rate, seconds, &base_rate);

  PowerSampler sampler(std::move(found.sensors), rate);
  sampler.start();
  std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
  sampler.stop();
  const double cpu = sampler.cpu_percent(), achieved = sampler.achieved_rate_hz();
  size_t samples = 0;
  for (const auto& s : sampler.snapshot()) samples += s.samples.size();
  fs::remove_all(root);

  std::printf("bench_power: %s, 4 rails, %.0f Hz requested, %.1f s each, SCHED_FIFO %s\n", fixture.filename().c_str(),
              rate, seconds, sampler.realtime() ? "yes" : "no (not permitted)");
  std::printf("  baseline (timer only, no reads): %8.1f Hz  %6.3f %% of one core\n", base_rate, base_cpu);
  std::printf("  sampler (4 preads + timestamps):  %8.1f Hz  %6.3f %% of one core  (%zu samples)\n", achieved, cpu, samples);
  std::printf("  ratio sampler/baseline CPU: %.2fx; reads cost %.3f %% of one core\n",
              base_cpu > 0 ? cpu / base_cpu : 0.0, cpu - base_cpu);
  const bool rate_ok = achieved >= 0.99 * rate, cpu_ok = cpu <= 2.0;
  std::printf("  goal >= %.0f Hz: %s; goal <= 2 %% of one core: %s\n", rate, rate_ok ? "met" : "NOT met",
              cpu_ok ? "met" : "NOT met");
  return 0;
}
