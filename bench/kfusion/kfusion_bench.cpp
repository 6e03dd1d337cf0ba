// One-command KinectFusion benchmark: kfusion-cpp, kfusion-opencl and the opencv-rgbd ICP
// baseline on the same generated sequence in one run, plus TSDF integration bandwidth against
// a memcpy measured in the same run. Prints fps, per-stage ms, ATE and the target ratios, and
// kfusion-cpp's kernels timed one by one on the ground-truth poses with a checksum of the
// raycast's maps (equal checksums from two builds: bit-identical raycasts).
//
//   kfusion_bench [--frames N] [--noise-free] [--only PLUGIN] [--rounds N]
//   (--only kernels: no plugin runs; --rounds: runs per plugin, taking turns, median shown; 3)
#include "cpu_backend.h"
#include "pose_math.h"
#include "tests/kfusion/scene_backend_setup.h"
#include "tests/kfusion/sequence_run.h"

#include <algorithm>
#include <bit>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace {

using namespace slamperf;
using Clock = std::chrono::steady_clock;

// CPU time of the whole process (all threads): on a machine shared with other work, the
// wall-clock fps depends on the load, the CPU time per frame much less.
double process_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec) * 1e-9;
}

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

bool have_plugin(const std::string& name) {
  const char* dir = std::getenv("SLAMPERF_PLUGIN_PATH");
  return dir && std::filesystem::exists(std::filesystem::path(dir) / ("lib" + name + ".so"));
}

// memcpy bandwidth, bytes read + written per second, best of several passes over 64 MiB.
double memcpy_bandwidth() {
  const size_t n = 64u << 20;
  std::vector<char> a(n, 1), b(n, 2);
  double best = 0;
  for (int i = 0; i < 8; ++i) {
    const auto t0 = Clock::now();
    std::memcpy(b.data(), a.data(), n);
    const double s = seconds_since(t0);
    best = std::max(best, 2.0 * static_cast<double>(n) / s);
    a[static_cast<size_t>(i)] = b[static_cast<size_t>(i) + 1];  // keep the copies observable
  }
  return best;
}

// The kernel-level measurements below walk every third frame of the sequence along its
// ground-truth poses, the camera started at `start` in the volume.
constexpr size_t kKernelFrameStep = 3;

Eigen::Matrix4d volume_pose(const test::SyntheticSequence& seq, const Eigen::Vector3d& start, size_t frame) {
  Eigen::Matrix4d T_volume_world = Eigen::Matrix4d::Identity();
  T_volume_world.topRightCorner<3, 1>() = start;
  return T_volume_world * seq.poses[frame];
}

void preprocess_frame(kfusion::CpuBackend& cpu, const test::SyntheticSequence& seq, size_t frame) {
  cpu.preprocess(seq.depth[frame].data(), static_cast<size_t>(seq.camera.width),
                 static_cast<float>(1.0 / seq.camera.depth_scale));
}

struct IntegrationBandwidth {
  double touched_bytes_per_s = 0;  // voxels updated (each read and written with a new value)
  double moved_bytes_per_s = 0;    // voxel bytes the kernel reads and writes (see below)
  double dense_bytes_per_s = 0;    // whole volume per integration (what a dense sweep moves)
  double ms_per_integration = 0;
};

// The CPU integration kernel on its own, along the ground-truth poses, with the row kernel
// `isa`. Both kernels read every voxel of the frustum-clipped line ranges; the portable one
// writes them all back (branch-free), the AVX-512 one writes the updated ones only.
IntegrationBandwidth integration_bandwidth(const test::SyntheticSequence& seq, const kfusion::VolumeShape& vol,
                                           const Eigen::Vector3d& start, kfusion::IntegrationIsa isa) {
  kfusion::CpuBackend cpu(test::backend_setup_for(seq.camera, vol));
  cpu.set_integration_isa(isa);
  double seconds = 0;
  uint64_t voxels = 0, visited = 0;
  size_t count = 0;
  for (size_t i = 0; i < seq.depth.size(); i += kKernelFrameStep) {
    preprocess_frame(cpu, seq, i);
    const auto t0 = Clock::now();
    cpu.integrate(kfusion::to_mat4f(volume_pose(seq, start, i)));
    seconds += seconds_since(t0);
    voxels += cpu.last_integrated_voxels();
    visited += cpu.last_visited_voxels();
    ++count;
  }
  const double voxel = sizeof(kfusion::Voxel);
  const double written = static_cast<double>(isa == kfusion::IntegrationIsa::portable ? visited : voxels);
  IntegrationBandwidth b;
  b.touched_bytes_per_s = static_cast<double>(voxels) * 2 * voxel / seconds;
  b.moved_bytes_per_s = (static_cast<double>(visited) + written) * voxel / seconds;
  b.dense_bytes_per_s = static_cast<double>(count) * static_cast<double>(vol.voxels()) * 2 * voxel / seconds;
  b.ms_per_integration = seconds * 1e3 / static_cast<double>(count);
  return b;
}

// kfusion-cpp's kernels one by one along the ground-truth poses (no tracking: each stage sees
// the same inputs whatever the others do), ms per call: where a frame's time goes.
struct StageTimes {
  double preprocess_ms = 0, pyramid_ms = 0, integrate_ms = 0, raycast_ms = 0;
  double icp_ms[kfusion::kPyramidLevels] = {};  // one ICP iteration per level
  uint64_t raycast_checksum = 0;
};

StageTimes cpu_stage_times(const test::SyntheticSequence& seq, const kfusion::VolumeShape& vol,
                           const Eigen::Vector3d& start) {
  const kfusion::BackendSetup setup = test::backend_setup_for(seq.camera, vol);
  kfusion::CpuBackend cpu(setup);
  double t[4] = {}, icp[kfusion::kPyramidLevels] = {};
  size_t count = 0;
  StageTimes st;
  std::vector<float> map(static_cast<size_t>(seq.camera.width * seq.camera.height) * 3);
  for (size_t i = 0; i < seq.depth.size(); i += kKernelFrameStep) {
    const kfusion::Mat4f pose = kfusion::to_mat4f(volume_pose(seq, start, i));
    auto t0 = Clock::now();
    preprocess_frame(cpu, seq, i);
    t[0] += seconds_since(t0);
    t0 = Clock::now();
    cpu.build_pyramid();
    t[1] += seconds_since(t0);
    if (count > 0) {  // an ICP iteration per level against the previous raycast, at the true pose
      const kfusion::Mat4f view = kfusion::to_mat4f(kfusion::camera_matrix(setup.k[0]) *
                                                    kfusion::rigid_inverse(volume_pose(seq, start, i - kKernelFrameStep)));
      for (int l = 0; l < kfusion::kPyramidLevels; ++l) {
        kfusion::Reduction r{};
        t0 = Clock::now();
        cpu.track(l, pose, view, r);
        icp[l] += seconds_since(t0);
      }
    }
    t0 = Clock::now();
    cpu.integrate(pose);
    t[2] += seconds_since(t0);
    t0 = Clock::now();
    cpu.raycast(pose);
    t[3] += seconds_since(t0);
    ++count;
    for (kfusion::MapKind kind : {kfusion::MapKind::kRaycastVertex, kfusion::MapKind::kRaycastNormal}) {
      cpu.read_map(kind, 0, map.data());
      for (float f : map) st.raycast_checksum = st.raycast_checksum * 1000003u + std::bit_cast<uint32_t>(f);
    }
  }
  const double n = static_cast<double>(count) / 1e3;
  st.preprocess_ms = t[0] / n;
  st.pyramid_ms = t[1] / n;
  st.integrate_ms = t[2] / n;
  st.raycast_ms = t[3] / n;
  for (int l = 0; l < kfusion::kPyramidLevels; ++l) st.icp_ms[l] = icp[l] * 1e3 / static_cast<double>(count - 1);
  return st;
}

void print(const char* isa, const IntegrationBandwidth& ib, double memcpy_bw) {
  std::printf("  integration (%s kernel) %.2f ms: updated voxels %.2f GB/s = %.0f%% of memcpy, voxel bytes read+written "
              "%.2f GB/s = %.0f%%, dense-volume equivalent %.2f GB/s = %.0f%%\n",
              isa, ib.ms_per_integration, ib.touched_bytes_per_s / 1e9, 100 * ib.touched_bytes_per_s / memcpy_bw,
              ib.moved_bytes_per_s / 1e9, 100 * ib.moved_bytes_per_s / memcpy_bw, ib.dense_bytes_per_s / 1e9,
              100 * ib.dense_bytes_per_s / memcpy_bw);
}

struct Result {
  std::string name;
  double fps = 0, ms = 0, ate_cm = 0, cpu_ms = 0;
  int lost = 0;
  std::vector<std::pair<std::string, double>> phase_ms;
  bool ran = false;
};

void print(const Result& r) {
  std::printf("%-16s %7.1f fps %7.2f ms/frame (cpu %7.2f ms)  ATE %6.2f cm  lost %3d ", r.name.c_str(), r.fps, r.ms,
              r.cpu_ms, r.ate_cm, r.lost);
  for (const auto& [name, ms] : r.phase_ms) std::printf(" %s %.2f", name.c_str(), ms);
  std::printf("\n");
}

Result run_kfusion(const std::string& plugin, const test::SyntheticSequence& seq,
                   const std::map<std::string, std::string>& params, bool show_logs) {
  Result r;
  r.name = plugin;
  const double cpu0 = process_cpu_seconds();
  const test::SequenceRun run = test::run_sequence(plugin, seq, params, false);
  const double frames = static_cast<double>(run.poses.size());
  r.cpu_ms = (process_cpu_seconds() - cpu0) * 1e3 / frames;  // includes init
  r.ms = static_cast<double>(run.process_ns) / 1e6 / frames;
  r.fps = 1e3 / r.ms;
  r.ate_cm = test::ate_rmse(seq, run) * 100;
  r.lost = test::lost_frames(run);
  for (const auto& p : run.phases) r.phase_ms.emplace_back(p.name, static_cast<double>(p.total_ns) / 1e6 / frames);
  for (const auto& l : run.logs)
    if (show_logs && (l.find("first launch") != std::string::npos || l.find("back-end") != std::string::npos))
      std::printf("  %s: %s\n", plugin.c_str(), l.c_str());
  r.ran = true;
  return r;
}

// opencv-rgbd needs RGB with the depth: a grey image shaded from the depth is enough for ICP.
Result run_opencv_icp(const test::SyntheticSequence& seq) {
  Result r;
  r.name = "opencv-rgbd/icp";
  test::PluginHarness h("opencv-rgbd");
  if (!h.configure({{"method", "icp"}})) return r;
  slamperf_sensor_info rgb = test::depth_sensor_info(seq.camera), depth = test::depth_sensor_info(seq.camera);
  rgb.id = 0;
  rgb.type = SLAMPERF_SENSOR_RGB;
  rgb.name = "rgb";
  rgb.camera.pixel_format = SLAMPERF_PIXEL_RGB8;
  if (!h.init({rgb, depth})) {
    std::printf("  opencv-rgbd: init failed: %s\n", h.logs().empty() ? "?" : h.logs().back().c_str());
    return r;
  }
  test::SequenceRun run;
  const double cpu0 = process_cpu_seconds();
  std::vector<uint8_t> img(seq.depth[0].size() * 3);
  for (size_t i = 0; i < seq.depth.size(); ++i) {
    for (size_t p = 0; p < seq.depth[i].size(); ++p)
      img[3 * p] = img[3 * p + 1] = img[3 * p + 2] = static_cast<uint8_t>(seq.depth[i][p] / 80);
    slamperf_frame f = test::depth_frame(seq, i);
    f.sensor_id = 0;
    f.data = img.data();
    f.stride_bytes = f.width * 3;
    f.size_bytes = img.size();
    f.pixel_format = SLAMPERF_PIXEL_RGB8;
    h.feed(f);
    h.feed(test::depth_frame(seq, i));
    Eigen::Matrix4d T;
    for (int k = 0; k < 16; ++k) T(k / 4, k % 4) = h.outputs().T_world_body[k];
    run.poses.push_back(T);
    run.status.push_back(h.outputs().tracking_status);
  }
  const double frames = static_cast<double>(run.poses.size());
  r.cpu_ms = (process_cpu_seconds() - cpu0) * 1e3 / frames;
  r.ms = static_cast<double>(h.process_ns()) / 1e6 / frames;
  r.fps = 1e3 / r.ms;
  r.ate_cm = test::ate_rmse(seq, run) * 100;
  r.lost = test::lost_frames(run);
  r.ran = true;
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  int frames = 300;
  bool noise = true;
  std::string only;
  int rounds = 3;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--frames" && i + 1 < argc) frames = std::atoi(argv[++i]);
    else if (a == "--noise-free") noise = false;
    else if (a == "--only" && i + 1 < argc) only = argv[++i];
    else if (a == "--rounds" && i + 1 < argc) rounds = std::atoi(argv[++i]);
    else {
      std::fprintf(stderr,
                   "kfusion_bench: unknown option '%s' (use --frames N, --noise-free, --only PLUGIN, --rounds N)\n",
                   a.c_str());
      return 2;
    }
  }
  if (rounds < 1) {
    std::fprintf(stderr, "kfusion_bench: --rounds must be >= 1\n");
    return 2;
  }
  if (frames < 10) {
    std::fprintf(stderr, "kfusion_bench: --frames must be >= 10\n");
    return 2;
  }
  setenv("SLAMPERF_PLUGIN_PATH", SLAMPERF_BENCH_PLUGIN_PATH, 0);
  setenv("POCL_CACHE_DIR", SLAMPERF_BENCH_POCL_CACHE, 0);

  test::SequenceOptions opt;
  opt.frames = frames;
  opt.kinect_noise = noise;
  opt.sweep_fraction = std::min(1.0, frames / 300.0);
  std::printf("kfusion bench: %d frames 320x240 (%s), volume 256^3 over 4.8 m, integration every frame\n", frames,
              noise ? "Kinect noise" : "noise-free");
  const test::SyntheticSequence seq = test::make_room_sequence(opt);
  // SLAMBench's comparison settings (docs/kfusion.md, speed).
  const std::map<std::string, std::string> params = {{"volume-size", "4.8,4.8,4.8"},
                                                     {"volume-resolution", "256,256,256"},
                                                     {"initial-position", "0.5,0.5,0.25"},
                                                     {"integration-rate", "1"}};
  // Each plugin `rounds` times, the plugins taking turns, and per plugin the run with the median
  // fps: the VM's speed drifts by tens of percent within a minute, and one run each, one after
  // the other, would put that drift into the ratios.
  std::vector<std::string> plugins;
  for (const char* p : {"kfusion-cpp", "kfusion-opencl", "opencv-rgbd"}) {
    if (!only.empty() && only != p) continue;
    if (have_plugin(p)) plugins.emplace_back(p);
    else std::printf("  %s not built: skipped\n", p);
  }
  std::vector<std::vector<Result>> runs(plugins.size());
  for (int round = 0; round < rounds; ++round)
    for (size_t i = 0; i < plugins.size(); ++i)
      runs[i].push_back(plugins[i] == "opencv-rgbd" ? run_opencv_icp(seq) : run_kfusion(plugins[i], seq, params, round == 0));
  std::vector<Result> results;
  for (std::vector<Result>& r : runs) {
    std::sort(r.begin(), r.end(), [](const Result& a, const Result& b) { return a.fps < b.fps; });
    results.push_back(r[r.size() / 2]);
    if (r.size() > 1) {
      std::printf("  %s fps over %d rounds:", r[0].name.c_str(), rounds);
      for (const Result& x : r) std::printf(" %.1f", x.fps);
      std::printf(" (median run below)\n");
    }
  }
  for (const Result& r : results)
    if (r.ran) print(r);

  // memcpy before and after the integration runs, the better of the two: the VM's memory
  // bandwidth drifts with its neighbours, and the higher reference gives the lower ratio.
  const kfusion::VolumeShape vol{{256, 256, 256}, {4.8f, 4.8f, 4.8f}};
  const Eigen::Vector3d start{2.4, 2.4, 1.2};
  double memcpy_bw = memcpy_bandwidth();
  const IntegrationBandwidth portable = integration_bandwidth(seq, vol, start, kfusion::IntegrationIsa::portable);
  const kfusion::IntegrationIsa best_isa = kfusion::best_integration_isa();
  const IntegrationBandwidth ib =
      best_isa == kfusion::IntegrationIsa::portable ? portable : integration_bandwidth(seq, vol, start, best_isa);
  memcpy_bw = std::max(memcpy_bw, memcpy_bandwidth());
  std::printf("memcpy %.2f GB/s (read+write, one thread, best of 16 x 64 MiB)\n", memcpy_bw / 1e9);
  print("portable", portable, memcpy_bw);
  if (best_isa != kfusion::IntegrationIsa::portable) print(kfusion::integration_isa_name(best_isa), ib, memcpy_bw);

  const StageTimes st = cpu_stage_times(seq, vol, start);
  std::printf("kfusion-cpp kernels on the ground-truth poses, ms per call: preprocessing %.2f, pyramid+maps %.2f, "
              "integration %.2f, raycast %.2f (checksum %016llx); one ICP iteration at level 0/1/2 %.3f/%.3f/%.3f\n",
              st.preprocess_ms, st.pyramid_ms, st.integrate_ms, st.raycast_ms,
              static_cast<unsigned long long>(st.raycast_checksum), st.icp_ms[0], st.icp_ms[1], st.icp_ms[2]);

  auto find = [&](const std::string& n) -> const Result* {
    for (const Result& r : results)
      if (r.name == n && r.ran) return &r;
    return nullptr;
  };
  const Result* cpp = find("kfusion-cpp");
  const Result* ocl = find("kfusion-opencl");
  const Result* cv = find("opencv-rgbd/icp");
  std::printf("ratios:\n");
  if (cpp && cv) std::printf("  kfusion-cpp / opencv-rgbd(icp) fps      %.2f  (goal >= 1)\n", cpp->fps / cv->fps);
  if (cpp && ocl) std::printf("  kfusion-opencl / kfusion-cpp fps        %.2f  (goal >= 0.67)\n", ocl->fps / cpp->fps);
  if (cpp) std::printf("  kfusion-cpp / SLAMBench OpenMP 13.5 fps %.2f  (goal >= 2)\n", cpp->fps / 13.5);
  if (ocl) std::printf("  kfusion-opencl / SLAMBench OpenCL 9.6   %.2f  (goal >= 2)\n", ocl->fps / 9.6);
  if (best_isa != kfusion::IntegrationIsa::portable)
    std::printf("  integration speed, %-6s / portable    %.2f\n", kfusion::integration_isa_name(best_isa),
                portable.ms_per_integration / ib.ms_per_integration);
  std::printf("  integration / memcpy bandwidth          %.2f  (goal >= 0.30; updated voxels; bytes read+written %.2f, "
              "dense-equivalent %.2f)\n",
              ib.touched_bytes_per_s / memcpy_bw, ib.moved_bytes_per_s / memcpy_bw, ib.dense_bytes_per_s / memcpy_bw);
  return 0;
}
