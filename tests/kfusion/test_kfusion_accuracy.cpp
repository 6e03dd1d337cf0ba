// 300-frame accuracy of both KinectFusion back-ends on the synthetic room sweep, at default
// parameters: ATE RMSE, lost frames, back-end agreement and the reconstructed surface.
#include "tests/kfusion/opencl_under_emulation.h"
#include "tests/kfusion/sequence_run.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>

namespace slamperf::test {
namespace {

bool have_plugin(const std::string& name) {
  const char* dir = std::getenv("SLAMPERF_PLUGIN_PATH");
  return dir && std::filesystem::exists(std::filesystem::path(dir) / ("lib" + name + ".so"));
}

void check_sequence(bool noise, double ate_limit_m) {
  SequenceOptions opt;
  opt.kinect_noise = noise;
  const SyntheticSequence seq = make_room_sequence(opt);
  std::vector<std::string> plugins = {"kfusion-cpp"};
  const std::string no_opencl = have_plugin("kfusion-opencl") ? opencl_missing_under_emulation() : "";
  if (have_plugin("kfusion-opencl") && no_opencl.empty()) plugins.push_back("kfusion-opencl");
  std::vector<SequenceRun> runs;
  for (const std::string& p : plugins) {
    runs.push_back(run_sequence(p, seq, {}, true));
    const SequenceRun& r = runs.back();
    const double ate = ate_rmse(seq, r);
    const CloudError ce = cloud_error(seq, r.cloud);
    std::cout << p << (noise ? " kinect-noise" : " noise-free") << ": ATE RMSE " << ate * 100
              << " cm, lost " << lost_frames(r) << ", " << ce.points << " cloud points, median "
              << ce.median_m * 1000 << " mm, p90 " << ce.p90_m * 1000 << " mm, "
              << static_cast<double>(r.process_ns) / 1e6 / static_cast<double>(r.poses.size())
              << " ms/frame\n";
    EXPECT_LE(ate, ate_limit_m) << p;
    EXPECT_EQ(lost_frames(r), 0) << p;
    EXPECT_GT(ce.points, 10000u) << p;
    EXPECT_LE(ce.median_m, 0.01) << p;
  }
  if (runs.size() == 2) {
    const PoseDifference d = max_pose_difference(runs[0], runs[1]);
    std::cout << "back-ends differ by at most " << d.max_translation_m * 1000 << " mm, "
              << d.max_rotation_deg << " deg\n";
    EXPECT_LE(d.max_translation_m, 0.001);
    EXPECT_LE(d.max_rotation_deg, 0.1);
  } else if (!no_opencl.empty()) {
    GTEST_SKIP() << "kfusion-cpp checked; kfusion-opencl and the back-ends' agreement not: " << no_opencl;
  } else {
    std::cout << "kfusion-opencl not built: back-end agreement not checked\n";
  }
}

TEST(KFusion300Frames, NoiseFreeAccurateForBothBackendsAndTheyAgree) { check_sequence(false, 0.01); }

TEST(KFusion300Frames, KinectNoiseAccurateForBothBackendsAndTheyAgree) { check_sequence(true, 0.02); }

}  // namespace
}  // namespace slamperf::test
