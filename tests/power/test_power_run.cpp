// The measurement providers of `slamperf run` (power, pinning, PAPI): power driven directly over
// a simulated board tree, and all of them end to end through the CLI with the no-op test
// plugin and `slamperf boards simulate`.
#include <gtest/gtest.h>

#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <fstream>
#include <thread>

#include "boards/profile/board_profile.h"
#include "boards/simulate/sensor_simulator.h"
#include "runner/run/providers/gpu_memory_measurement.h"
#include "runner/run/providers/power_measurement.h"
#include "tests/power/power_fixtures.h"
#include "tests/run/run_test_data.h"
#include "tests/support/test_support.h"

using namespace slamperf;
using slamperf::test::copy_fixture;
using slamperf::test::TempDir;

namespace {

// Runs the simulator over `root` at a fixed load until destroyed.
struct SimulatedBoard {
  std::atomic<bool> stop{false};
  std::thread thread;
  SimulatedBoard(const std::string& board, const std::filesystem::path& root, double load) {
    thread = std::thread([=, this] {
      boards::SimulatorOptions o{root, 0, 0, load};
      boards::run_simulator(boards::find_profile(board), o, stop);
    });
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  ~SimulatedBoard() {
    stop = true;
    thread.join();
  }
};

}  // namespace

TEST(PowerMeasurement, EnergyBlockColumnsRawSamplesAndManifest) {
  TempDir dir;
  const auto root = copy_fixture("odroid-xu3-mainline", dir.path());
  SimulatedBoard sim("odroid-xu3", root, 0.5);
  auto board = std::make_shared<run::BoardContext>("auto", root, true);
  run::PowerMeasurement m({500, 0.2}, board);
  std::filesystem::create_directories(dir / "out");
  m.begin_run({dir / "out", {"alg"}});
  std::vector<run::FrameInterval> frames;
  for (int k = 0; k < 5; ++k) {
    const int64_t b = power::monotonic_ns();
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    frames.push_back({k, b, power::monotonic_ns()});
  }
  nlohmann::json block;
  m.end_algorithm("alg", frames, block);
  nlohmann::json summary = {{"algorithms", nlohmann::json::array({{{"alias", "alg"}, {"energy", block["energy"]}}})}};
  nlohmann::json manifest;
  m.end_run(summary, manifest);

  // Half load on every rail: A15 3.075 + A7 0.325 + GPU 0.09 + MEM 0.285 W (profile waveform).
  const double watts = 3.775;
  double seconds = 0;
  for (const auto& f : frames) seconds += static_cast<double>(f.end_ns - f.begin_ns) * 1e-9;
  const auto& e = summary["algorithms"][0]["energy"];
  EXPECT_EQ(e["scope_total"]["rails"], nlohmann::json::array({"A15", "A7", "GPU", "MEM"}));
  EXPECT_NEAR(e["scope_total"]["J_total"].get<double>(), watts * seconds, watts * seconds * 0.01) << e.dump(1);
  EXPECT_NEAR(e["rails"]["A15"]["W_mean"].get<double>(), 3.075, 0.01);
  EXPECT_NEAR(e["idle_W"].get<double>(), watts, 0.01);  // constant load: idle = busy
  EXPECT_NEAR(e["dynamic_J"].get<double>(), 0, 0.01);
  EXPECT_FALSE(e["resolution_limited"].get<bool>());  // 50 ms frames, 4 ms sensor
  EXPECT_DOUBLE_EQ(e["sensor_period_s"].get<double>(), 0.004);
  EXPECT_GE(e["sampler_cpu_percent"].get<double>(), 0);
  // Energy per frame: its own file, keyed by algorithm and frame.
  const auto table = test::read_frames(dir / "out/frame_energy.csv");
  EXPECT_EQ(table.header, (std::vector<std::string>{"algorithm", "frame", "energy_A15_j", "energy_A7_j", "energy_GPU_j",
                                                    "energy_MEM_j", "energy_total_j", "energy_resolution_limited"}));
  ASSERT_EQ(table.rows.size(), 5u);
  EXPECT_EQ(table.rows[2][0], "alg");
  EXPECT_EQ(table.rows[2][1], "2");
  // Expected from the frame's own measured duration (sleep_for(50 ms) overruns under load).
  const double frame2_s = static_cast<double>(frames[2].end_ns - frames[2].begin_ns) * 1e-9;
  EXPECT_NEAR(std::stod(table.rows[2][2]), 3.075 * frame2_s, 3.075 * frame2_s * 0.05);
  EXPECT_EQ(table.rows[0][7], "0");
  EXPECT_EQ(manifest["measurements"]["board"]["board"], "odroid-xu3");
  const auto& p = manifest["measurements"]["power"];
  EXPECT_EQ(p["energy_per_frame"], "frame_energy.csv");
  EXPECT_EQ(p["rails"].size(), 4u);
  EXPECT_EQ(p["rails"][0]["driver"], "ina231-hwmon");
  EXPECT_TRUE(p["rails"][0]["valid"].get<bool>());
  EXPECT_GT(p["sampler"]["achieved_hz"].get<double>(), 250);
  EXPECT_TRUE(p["idle"]["rails"]["A15"]["drift_W"].is_number());
  const auto csv = test::read_file(dir / "out/power.csv");
  EXPECT_EQ(csv.rfind("t_ns,rail,value,unit\n", 0), 0u);
  EXPECT_NE(csv.find(",MEM,"), std::string::npos);
}

// Board GPU memory (Tegra nvmap) of the running algorithm's process, polled beside the frames,
// lands in gpu_nvmap.csv keyed by algorithm and frame: frames.csv is not touched.
TEST(GpuMemoryMeasurement, NvmapBytesPerFrameGoToTheirOwnFile) {
  TempDir dir;
  const auto root = copy_fixture("jetson-nano-jp4", dir.path());
  // This process plays the algorithm's child: its pid owns 64 MiB + 4 MiB.
  const std::string pid = std::to_string(getpid());
  std::ofstream(root / "sys/kernel/debug/nvmap/iovmm/maps")
      << "CLIENT PROCESS PID SIZE\nuser slamperf " << pid << " 65536K\nuser slamperf " << pid << " 4096K\ntotal 69632K\n";
  auto board = std::make_shared<run::BoardContext>("auto", root, true);
  run::GpuMemoryMeasurement m(board);
  std::filesystem::create_directories(dir / "out");
  m.begin_run({dir / "out", {"alg"}});
  m.child_setup("alg");
  std::this_thread::sleep_for(std::chrono::milliseconds(250));  // the poller runs at 10 Hz
  std::vector<run::FrameInterval> frames;
  for (int k = 0; k < 3; ++k) frames.push_back({10 + k, power::monotonic_ns(), power::monotonic_ns()});
  nlohmann::json block, summary, manifest;
  m.end_algorithm("alg", frames, block);
  m.end_run(summary, manifest);
  const auto table = test::read_frames(dir / "out/gpu_nvmap.csv");
  EXPECT_EQ(table.header, (std::vector<std::string>{"algorithm", "frame", "gpu_nvmap_bytes"}));
  ASSERT_EQ(table.rows.size(), 3u);
  EXPECT_EQ(table.rows[0], (std::vector<std::string>{"alg", "10", std::to_string(69632 * 1024)}));
  EXPECT_EQ(manifest["measurements"]["gpu_memory"]["file"], "gpu_nvmap.csv") << manifest.dump(1);
  EXPECT_EQ(manifest["measurements"]["board"]["board"], "jetson-nano");
}

TEST(PowerRun, EndToEndOnASimulatedXu3WithPinningAndPapi) {
  TempDir dir;
  const auto root = copy_fixture("odroid-xu3-vendor", dir.path());
  const auto pidfile = dir / "sim.pid";
  auto sim = test::run_command("'" + test::slamperf_exe().string() + "' boards simulate --board odroid-xu3 --root '" +
                               root.string() + "' --duration 30 > /dev/null 2>&1 & echo $! > '" + pidfile.string() + "'");
  ASSERT_EQ(sim.exit_code, 0);
  const int pid = std::stoi(test::read_file(pidfile));
  const auto out = dir / "out";
  auto r = test::run_slamperf("run -i '" + test::rgbd_sequence().string() + "' -a test-noop -o '" + out.string() +
                              "' --board odroid-xu3 --power --sysfs-root '" + root.string() +
                              "' --idle-baseline 0.6 --pin cpus:0 --papi PAPI_TOT_CYC");
  kill(pid, SIGTERM);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto summary = test::read_json(out / "summary.json");
  auto e = test::algorithm_block(summary, "test-noop")["energy"];
  ASSERT_TRUE(e.is_object()) << summary.dump(1);
  EXPECT_TRUE(e["resolution_limited"].get<bool>());  // ms frames against a 264 ms sensor
  EXPECT_DOUBLE_EQ(e["sensor_period_s"].get<double>(), 0.263808);
  EXPECT_GT(e["scope_total"]["J_total"].get<double>(), 0);
  EXPECT_GT(e["idle_W"].get<double>(), 0.5);  // the enabled sensors publish the idle waveform
  // frames.csv has the PAPI column from its first line; the energy per frame, known only
  // after the run, is in frame_energy.csv, one row per frames.csv row.
  auto frames = test::read_frames(out / "frames.csv");
  EXPECT_GE(frames.column("papi_PAPI_TOT_CYC"), 0);
  EXPECT_LT(frames.column("energy_total_j"), 0);
  auto energy = test::read_frames(out / "frame_energy.csv");
  for (const char* c : {"algorithm", "frame", "energy_A15_j", "energy_MEM_j", "energy_total_j", "energy_resolution_limited"})
    EXPECT_GE(energy.column(c), 0) << c;
  ASSERT_EQ(energy.rows.size(), frames.rows.size());
  EXPECT_EQ(energy.rows.back()[1], frames.rows.back()[static_cast<size_t>(frames.column("frame"))]);
  EXPECT_FALSE(energy.rows.back()[static_cast<size_t>(energy.column("energy_total_j"))].empty());
  auto manifest = test::read_json(out / "manifest.json");
  EXPECT_EQ(manifest["measurements"]["board"]["board"], "odroid-xu3");
  EXPECT_EQ(manifest["measurements"]["power"]["rails"][0]["driver"], "ina231-vendor");
  const auto& child = manifest["algorithms"][0]["measurements"];
  EXPECT_EQ(child["pin"]["bound_cpus"], nlohmann::json::array({0})) << child.dump(1);
  EXPECT_TRUE(child["papi"].is_object());
  // On this PMU-less VM PAPI cannot count: a warning that names the reason; the run went on.
  if (!child["papi"]["counting"].get<bool>()) {
    EXPECT_NE(r.err.find("papi: warning"), std::string::npos) << r.err;
  }
  EXPECT_TRUE(std::filesystem::exists(out / "power.csv"));
}

// Each provider starts only with its own options: pinning alone resolves the board (for its
// clusters) but samples no power, polls no GPU memory and writes no power files.
TEST(PowerRun, PinAloneStartsNoPowerMachinery) {
  TempDir dir;
  const auto out = dir / "out";
  auto r = test::run_slamperf("run -i '" + test::rgbd_sequence().string() + "' -a test-noop -o '" + out.string() +
                              "' --pin cpus:0");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto manifest = test::read_json(out / "manifest.json");
  const auto& m = manifest["measurements"];
  EXPECT_TRUE(m.contains("pin")) << m.dump(1);
  EXPECT_FALSE(m.contains("power")) << m.dump(1);
  EXPECT_FALSE(m.contains("gpu_memory")) << m.dump(1);
  EXPECT_FALSE(test::algorithm_block(test::read_json(out / "summary.json"), "test-noop").contains("energy"));
  EXPECT_FALSE(std::filesystem::exists(out / "power.csv"));
  EXPECT_FALSE(std::filesystem::exists(out / "frame_energy.csv"));
  EXPECT_TRUE(manifest["algorithms"][0]["measurements"]["pin"].is_object()) << manifest["algorithms"][0].dump(1);
}

TEST(PowerRun, GpuMemoryAloneStartsOnlyItsPoller) {
  TempDir dir;
  const auto out = dir / "out";
  auto r = test::run_slamperf("run -i '" + test::rgbd_sequence().string() + "' -a test-noop -o '" + out.string() +
                              "' --gpu-memory");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto manifest = test::read_json(out / "manifest.json");
  const auto& m = manifest["measurements"];
  EXPECT_TRUE(m.contains("gpu_memory")) << m.dump(1);
  EXPECT_FALSE(m.contains("power")) << m.dump(1);
  EXPECT_FALSE(m.contains("pin")) << m.dump(1);
  EXPECT_FALSE(std::filesystem::exists(out / "power.csv"));
}

TEST(PowerRun, BadMeasurementOptionsAreClearErrors) {
  TempDir dir;
  // --overwrite: a run that fails once the folder is made leaves a summary.json saying so.
  const std::string run =
      "run -i '" + test::rgbd_sequence().string() + "' -a test-noop --overwrite -o '" + (dir / "o").string() + "' ";
  auto r = test::run_slamperf(run + "--power-rate 5");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--power-rate needs --power"), std::string::npos) << r.err;
  r = test::run_slamperf(run + "--pin medium");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--pin medium"), std::string::npos) << r.err;
  r = test::run_slamperf(run + "--board odroid-c2 --power");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("unknown board 'odroid-c2'"), std::string::npos) << r.err;
  r = test::run_slamperf(run + "--power --sysfs-root '" + test::fixture("odroid-xu4").string() + "'");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("board odroid-xu4: no power rail found"), std::string::npos) << r.err;
  const auto summary = test::read_json(dir / "o/summary.json");
  EXPECT_EQ(summary["status"], "failed") << summary.dump(1);
  EXPECT_NE(summary["error"].get<std::string>().find("no power rail found"), std::string::npos) << summary.dump(1);
  r = test::run_slamperf(run + "--power --power --sysfs-root /");
  EXPECT_EQ(r.exit_code, 2) << r.err;
}
