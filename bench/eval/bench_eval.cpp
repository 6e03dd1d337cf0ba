// bench_eval: APE (SE(3)) + RPE (Δ = 1 frame) + KITTI segments on KITTI 00 (4,541 poses)
// with the metrics library and with the straightforward reference of the tests, ratio measured
// in the same run. The whole `slamperf eval` process is timed by bench_footprint.
#include <unistd.h>

#include <algorithm>
#include <boost/program_options.hpp>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <random>
#include <string>
#include <vector>

#include "runner/common/error.h"
#include "runner/metrics/evaluate.h"
#include "runner/trajectory/trajectory_io.h"
#include "tests/metrics/reference_metrics.h"

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using slamperf::Trajectory;

namespace {

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : (v[v.size() / 2 - 1] + v[v.size() / 2]) / 2;
}

// A drifting odometry estimate: every GT step perturbed (seeded), then chained.
Trajectory drifting_estimate(const Trajectory& gt) {
  std::mt19937 rng(42);
  std::normal_distribution<double> rot(0.0, 2e-4), trans(0.0, 5e-3);
  Trajectory est;
  est.stamp_kind = gt.stamp_kind;
  Eigen::Isometry3d p = gt.poses[0];
  est.push_back(gt.stamps_ns[0], p);
  for (std::size_t i = 1; i < gt.size(); ++i) {
    Eigen::Isometry3d step = gt.poses[i - 1].inverse(Eigen::Isometry) * gt.poses[i];
    Eigen::Isometry3d noise = Eigen::Isometry3d::Identity();
    noise.linear() = (Eigen::AngleAxisd(rot(rng), Eigen::Vector3d::UnitX()) *
                      Eigen::AngleAxisd(rot(rng), Eigen::Vector3d::UnitY()) *
                      Eigen::AngleAxisd(rot(rng), Eigen::Vector3d::UnitZ()))
                         .toRotationMatrix();
    noise.translation() = Eigen::Vector3d(trans(rng), trans(rng), trans(rng));
    p = p * step * noise;
    est.push_back(gt.stamps_ns[i], p);
  }
  return est;
}

struct Numbers {
  double ape_rmse, rpe_rmse, t_rel, r_rel;
};

Numbers run_library(const Trajectory& gt, const Trajectory& est) {
  slamperf::metrics::EvalOptions o;
  o.kitti_segments = true;
  const auto r = slamperf::metrics::evaluate(gt, est, o);
  return {r.ape.rmse, r.rpe.trans.rmse, r.kitti->t_rel_percent, r.kitti->r_rel_deg_per_100m};
}

Numbers run_reference(const Trajectory& gt, const Trajectory& est) {
  namespace ref = slamperf::reference;
  std::vector<double> tg(gt.size()), te(est.size());
  for (std::size_t i = 0; i < gt.size(); ++i) tg[i] = static_cast<double>(gt.stamps_ns[i]);
  for (std::size_t i = 0; i < est.size(); ++i) te[i] = static_cast<double>(est.stamps_ns[i]);
  const auto pairs = ref::evo_associate(tg, te, 0.01, 0);
  ref::Matrices q, p;
  for (auto [i, j] : pairs) q.push_back(gt.poses[i].matrix()), p.push_back(est.poses[j].matrix());
  const auto [t, c] = ref::umeyama(p, q, false);
  const auto aligned = ref::apply_sim3(p, t, c);
  const auto ape = ref::stats(ref::ape(q, aligned));
  const auto rpe = ref::stats(ref::rpe_frames(q, aligned, 1).first);
  const auto [t_rel, r_rel] = ref::kitti_stats(ref::kitti_devkit(q, aligned));
  return {ape.rmse, rpe.rmse, t_rel, r_rel};
}

template <class F>
double time_median(int repeat, F f) {
  std::vector<double> times;
  for (int k = 0; k < repeat; ++k) {
    const auto t0 = Clock::now();
    f();
    times.push_back(seconds_since(t0));
  }
  return median(times);
}

}  // namespace

int main(int argc, char** argv) try {
  namespace po = boost::program_options;
  int repeat = 10;
  std::string data = std::getenv("SLAMPERF_SHARED_DATA") ? std::getenv("SLAMPERF_SHARED_DATA")
                                                         : SLAMPERF_DEFAULT_SHARED_DATA;
  po::options_description desc("bench_eval options");
  desc.add_options()("help,h", "this help")("repeat", po::value(&repeat)->default_value(10), "repetitions")(
      "data", po::value(&data), "shared data directory");
  po::variables_map vm;
  po::store(po::parse_command_line(argc, argv, desc), vm);
  po::notify(vm);
  if (vm.count("help")) {
    std::cout << desc;
    return 0;
  }
  const fs::path gt_path = fs::path(data) / "kitti_odom_poses/dataset/kitti_odom/gt_poses/00.txt";
  if (!fs::exists(gt_path)) throw slamperf::UserError(gt_path.string() + ": not found (set --data)");
  const Trajectory gt = slamperf::read_trajectory(gt_path);
  const Trajectory est = drifting_estimate(gt);
  const fs::path tmp = fs::temp_directory_path() / ("bench_eval_" + std::to_string(getpid()));
  fs::create_directories(tmp);
  const fs::path est_path = tmp / "00_est.txt";
  slamperf::write_kitti(est_path, est);
  const Trajectory est_read = slamperf::read_trajectory(est_path);

  std::printf("KITTI 00: %zu poses; estimate = GT with seeded per-step noise (%s)\n", gt.size(),
              est_path.c_str());
  const Numbers lib = run_library(gt, est_read), ref = run_reference(gt, est_read);
  std::printf("library   : APE rmse %.9f m, RPE rmse %.9f m, t_rel %.6f %%, r_rel %.6f deg/100m\n",
              lib.ape_rmse, lib.rpe_rmse, lib.t_rel, lib.r_rel);
  std::printf("reference : APE rmse %.9f m, RPE rmse %.9f m, t_rel %.6f %%, r_rel %.6f deg/100m\n",
              ref.ape_rmse, ref.rpe_rmse, ref.t_rel, ref.r_rel);

  const double t_lib = time_median(repeat, [&] { run_library(gt, est_read); });
  const double t_ref = time_median(std::max(1, repeat / 2), [&] { run_reference(gt, est_read); });
  std::printf("evaluate() APE+RPE+KITTI: library %.3f ms, reference %.3f ms, speed-up x%.1f\n",
              t_lib * 1e3, t_ref * 1e3, t_ref / t_lib);
  const double t_read = time_median(repeat, [&] {
    slamperf::read_trajectory(gt_path);
    slamperf::read_trajectory(est_path);
  });
  std::printf("reading both files: %.3f ms\n", t_read * 1e3);

  fs::remove_all(tmp);
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "bench_eval: error: %s\n", e.what());
  return 1;
}
