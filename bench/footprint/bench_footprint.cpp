// bench_footprint: what the runner costs the board it measures on, against the goals:
//   * a `slamperf version` process (start-up + exit), goal <= 5 ms;
//   * a `slamperf eval` process on KITTI 00 (APE + RPE + KITTI segments), goal >= 40x faster
//     than evo's two processes (`evo_ape -a` + `evo_rpe`, 0.94 s: measured elsewhere, evo is
//     not installed here, so that figure is a stated reference, not measured in this run);
//   * the shared libraries the runner loads (`ldd`), goal <= 20;
//   * the runner's own peak RSS during `run -a test-noop`, goal <= 16 MiB beyond the frames in
//     flight (the prefetch ring of 4 frames, docs/run.md);
//   * with --bundle-build <dir> (a configured cross build, e.g. build/aarch64, with its
//     `bundle-contents` built): the `slamperf deploy` bundle of that build, assembled as deploy
//     does into a scratch folder, without opencv-rgbd (goal <= 40 MiB) and with every bundled
//     plugin (goal <= 120 MiB).
// One command: build/host/bin/bench_footprint [--repeat N] [--bundle-build DIR]
#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "runner/common/error.h"
#include "runner/deploy/bundle_assembler.h"

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

constexpr double kEvoSeconds = 0.94;  // evo_ape -a + evo_rpe on KITTI 00, measured elsewhere
constexpr int kPrefetchRing = 4;      // frames in flight in `slamperf run` (frame_feeder)

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : (v[v.size() / 2 - 1] + v[v.size() / 2]) / 2;
}

// stdout goes to /dev/null; so does stderr with `env_assignment` (the run's end-of-run table).
// posix_spawn (vfork-like): the child does not copy this process's page tables, a cost that
// would be counted in the child's CPU time.
pid_t spawn(const std::vector<std::string>& argv, const char* env_assignment = nullptr) {
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  std::vector<char*> env;
  for (char** e = environ; *e; ++e) env.push_back(*e);
  if (env_assignment) env.push_back(const_cast<char*>(env_assignment));
  env.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  if (env_assignment) posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  pid_t pid = -1;
  const int error = posix_spawn(&pid, args[0], &actions, nullptr, args.data(), env.data());
  posix_spawn_file_actions_destroy(&actions);
  if (error != 0) {
    std::fprintf(stderr, "bench_footprint: cannot start %s: %s\n", args[0], std::strerror(error));
    std::exit(1);
  }
  return pid;
}

// Waits for `pid`; exits the bench when it failed. Returns its CPU time (user + system), s.
double expect_success(pid_t pid, const std::string& what) {
  int status = 0;
  rusage usage{};
  wait4(pid, &status, 0, &usage);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::fprintf(stderr, "bench_footprint: %s failed (status %d)\n", what.c_str(), status);
    std::exit(1);
  }
  auto seconds = [](const timeval& t) { return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_usec) * 1e-6; };
  return seconds(usage.ru_utime) + seconds(usage.ru_stime);
}

struct ProcessTime {
  double wall = 0, cpu = 0;  // medians, seconds
};

// Whole processes, after one unmeasured run that warms the page cache. The CPU time is what a
// loaded machine does not inflate; on an idle one the wall time comes down to it.
ProcessTime process_time(const std::vector<std::string>& argv, int repeat) {
  std::vector<double> wall, cpu;
  for (int k = 0; k <= repeat; ++k) {
    const auto t0 = Clock::now();
    const double c = expect_success(spawn(argv), argv[1]);
    if (k == 0) continue;
    wall.push_back(std::chrono::duration<double>(Clock::now() - t0).count());
    cpu.push_back(c);
  }
  return {median(wall), median(cpu)};
}

int ldd_count(const std::string& exe) {
  const std::string cmd = "ldd '" + exe + "'";
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return -1;
  int lines = 0;
  for (int c; (c = std::fgetc(p)) != EOF;) lines += c == '\n';
  return pclose(p) == 0 ? lines : -1;
}

// VmHWM of a running process, in KiB; 0 once it is gone.
long peak_rss_kib(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("VmHWM:", 0) == 0) return std::atol(line.c_str() + 6);
  return 0;
}

// The runner's (parent's) own peak RSS while it runs `args`, polled until it exits.
long runner_peak_rss_kib(const std::vector<std::string>& argv, const char* env) {
  const pid_t pid = spawn(argv, env);
  long peak = 0;
  for (int status = 0; waitpid(pid, &status, WNOHANG) == 0;) {
    peak = std::max(peak, peak_rss_kib(pid));
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return peak;
}

// The ground truth with a drift growing along the sequence added to every translation: an
// estimate of the same length whose errors are not zero.
void write_drifting_copy(const fs::path& gt, const fs::path& est) {
  std::ifstream in(gt);
  std::ofstream out(est);
  int row = 0;
  for (std::string line; std::getline(in, line); ++row) {
    double m[12];
    if (std::sscanf(line.c_str(), "%lf %lf %lf %lf %lf %lf %lf %lf %lf %lf %lf %lf", &m[0], &m[1], &m[2], &m[3], &m[4],
                    &m[5], &m[6], &m[7], &m[8], &m[9], &m[10], &m[11]) != 12)
      continue;
    m[3] += 1e-3 * row, m[7] -= 5e-4 * row, m[11] += 2e-3 * (row % 7);
    char text[512];
    std::snprintf(text, sizeof text, "%.9e %.9e %.9e %.9e %.9e %.9e %.9e %.9e %.9e %.9e %.9e %.9e\n", m[0], m[1], m[2],
                  m[3], m[4], m[5], m[6], m[7], m[8], m[9], m[10], m[11]);
    out << text;
  }
}

const char* verdict(bool met) { return met ? "met" : "NOT met"; }

double mib(uint64_t bytes) { return static_cast<double>(bytes) / (1 << 20); }

// The bundle `slamperf deploy` would copy for the build in `build_dir`, with all its plugins and
// without opencv-rgbd (which brings OpenCV's contrib modules).
void bundle_sizes(const fs::path& build_dir, const fs::path& work) {
  namespace deploy = slamperf::deploy;
  deploy::BuildOutputs all;
  try {
    all = deploy::read_build_outputs(build_dir);
  } catch (const slamperf::UserError& e) {
    std::printf("  bundle                            skipped: %s\n", e.what());
    return;
  }
  std::string names;
  for (const auto& p : all.plugins) names += (names.empty() ? "" : ", ") + p.stem().string().substr(3);
  std::printf("  %s bundle of %s (plugins: %s)\n", all.architecture.c_str(), build_dir.c_str(), names.c_str());
  deploy::BuildOutputs lean = all;
  std::erase_if(lean.plugins, [](const fs::path& p) { return p.filename() == "libopencv-rgbd.so"; });
  const bool has_rgbd = lean.plugins.size() != all.plugins.size();
  for (const auto& [outputs, what, goal] :
       {std::tuple{&lean, "without opencv-rgbd", 40.0}, std::tuple{&all, "with every plugin  ", 120.0}}) {
    if (outputs == &all && !has_rgbd) {
      std::printf("  -> with every plugin: opencv-rgbd is not in this build, not measured\n");
      continue;
    }
    const deploy::Bundle b = deploy::assemble_bundle(*outputs, work / ("bundle-" + std::to_string(outputs == &all)), "");
    std::printf("  -> %s %7.1f MiB in %zu files (goal <= %.0f MiB: %s); debug bundle beside it %.1f MiB\n", what,
                mib(b.bytes), b.files, goal, verdict(mib(b.bytes) <= goal), mib(b.debug_bytes));
    std::vector<std::pair<uint64_t, std::string>> largest;
    for (const auto& e : fs::recursive_directory_iterator(b.dir))
      if (e.is_regular_file()) largest.emplace_back(e.file_size(), fs::relative(e.path(), b.dir).string());
    std::sort(largest.rbegin(), largest.rend());
    largest.resize(std::min<std::size_t>(largest.size(), 6));
    std::string text;
    for (const auto& [bytes, name] : largest) text += "  " + name + " " + std::to_string(bytes >> 20) + " MiB";
    std::printf("     largest:%s\n", text.c_str());
  }
}

}  // namespace

int main(int argc, char** argv) {
  int repeat = 10;
  fs::path bundle_build;
  for (int i = 1; i + 1 < argc; ++i) {
    if (std::string(argv[i]) == "--repeat") repeat = std::max(1, std::atoi(argv[i + 1]));
    if (std::string(argv[i]) == "--bundle-build") bundle_build = argv[i + 1];
  }
  const std::string exe = SLAMPERF_EXE;
  const char* data_env = std::getenv("SLAMPERF_SHARED_DATA");
  const fs::path data = data_env ? data_env : SLAMPERF_DEFAULT_SHARED_DATA;
  const fs::path poses = data / "kitti_odom_poses/dataset/kitti_odom";
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  const fs::path work = fs::temp_directory_path() / ("bench_footprint_" + std::to_string(getpid()));
  fs::create_directories(work);
  std::printf("runner footprint: %s\n", exe.c_str());

  // What any process costs here (the machine's floor, which a loaded machine raises).
  const ProcessTime floor = process_time({"/bin/true", "true"}, 2 * repeat);
  std::printf("  `/bin/true` process (the floor)    %7.1f ms wall, %5.1f ms CPU, medians of %d\n", floor.wall * 1e3,
              floor.cpu * 1e3, 2 * repeat);
  const ProcessTime version = process_time({exe, "version"}, 2 * repeat);
  std::printf("  `slamperf version` process        %7.1f ms wall, %5.1f ms CPU, medians of %d (goal <= 5 ms: %s wall, %s CPU)\n",
              version.wall * 1e3, version.cpu * 1e3, 2 * repeat, verdict(version.wall <= 0.005), verdict(version.cpu <= 0.005));

  const fs::path gt = poses / "gt_poses/00.txt", est = work / "00_est.txt";
  if (!fs::exists(gt)) {
    std::printf("  `slamperf eval` process          skipped: %s not found (set SLAMPERF_SHARED_DATA)\n", gt.c_str());
  } else {
    write_drifting_copy(gt, est);
    const ProcessTime eval =
        process_time({exe, "eval", "--ref", gt.string(), "--est", est.string(), "--kitti-segments", "--json"}, repeat);
    std::printf("  `slamperf eval` process, KITTI 00  %7.1f ms wall, %5.1f ms CPU, medians of %d (APE + RPE + segments)\n",
                eval.wall * 1e3, eval.cpu * 1e3, repeat);
    std::printf("  reference: evo_ape -a + evo_rpe    %7.0f ms (measured elsewhere: evo is not installed here)\n",
                kEvoSeconds * 1e3);
    std::printf("  -> %.1fx evo's two processes by wall time, %.1fx by CPU time (goal >= 40x: %s wall, %s CPU)\n",
                kEvoSeconds / eval.wall, kEvoSeconds / eval.cpu, verdict(kEvoSeconds / eval.wall >= 40),
                verdict(kEvoSeconds / eval.cpu >= 40));
  }

  const int libs = ldd_count(exe);
  std::printf("  shared objects the runner loads  %7d (ldd lines, vdso and loader included; goal <= 20: %s)\n", libs,
              verdict(libs >= 0 && libs <= 20));

  const fs::path plugins = fs::path(exe).parent_path().parent_path() / "plugins";
  if (!fs::exists(plugins / "libtest-noop.so")) {
    std::printf("  runner RSS during run            skipped: %s/libtest-noop.so not built\n", plugins.c_str());
  } else {
    const fs::path seq = work / "room.spseq";
    const int frames = 100;
    expect_success(spawn({exe, "generate", "-o", seq.string(), "--frames", std::to_string(frames)}), "generate");
    const std::string env = "SLAMPERF_PLUGIN_PATH=" + plugins.string();
    const long kib = runner_peak_rss_kib({exe, "run", "-i", seq.string(), "-a", "test-noop", "-o", (work / "out").string()},
                                         env.c_str());
    // The generated room: 640x480 RGB (3 bytes) + depth (2 bytes) per frame.
    const double in_flight_mib = kPrefetchRing * 640.0 * 480 * 5 / (1 << 20);
    const double beyond = static_cast<double>(kib) / 1024 - in_flight_mib;
    std::printf("  runner peak RSS, run -a test-noop %6.1f MiB (%d frames 640x480 RGB-D; %.1f MiB of them in flight)\n",
                static_cast<double>(kib) / 1024, frames, in_flight_mib);
    std::printf("  -> %.1f MiB beyond the frames in flight   (goal <= 16 MiB: %s)\n", beyond, verdict(beyond <= 16));
  }
  if (!bundle_build.empty()) bundle_sizes(bundle_build, work);
  fs::remove_all(work);
  return 0;
}
