#include "pipeline.h"

#include "pose_math.h"

#include <cmath>

namespace slamperf::kfusion {

Pipeline::Pipeline(const Config& config, const BackendSetup& setup,
                   std::unique_ptr<Backend> backend)
    : config_(config), setup_(setup), backend_(std::move(backend)) {
  T_volume_camera0_ = Eigen::Matrix4d::Identity();
  for (int i = 0; i < 3; ++i)
    T_volume_camera0_(i, 3) = config.initial_position[static_cast<size_t>(i)] * setup.volume.dim[i];
  T_volume_camera_ = T_volume_camera0_;
  T_volume_reference_ = T_volume_camera0_;
  rendering_.assign(setup.compute.pixels() * 3, 0);
}

Eigen::Matrix4d Pipeline::T_camera0_camera() const {
  return rigid_inverse(T_volume_camera0_) * T_volume_camera_;
}

bool Pipeline::track() {
  const Eigen::Matrix4d old_pose = T_volume_camera_;
  const Mat4f view = to_mat4f(camera_matrix(setup_.k[0]) * rigid_inverse(T_volume_reference_));
  Reduction red{};
  double sums[Reduction::kSize] = {};
  bool have_level0_sums = false;
  IcpLoop loop{{}, config_.icp_threshold};
  for (int l = 0; l < kPyramidLevels; ++l) loop.iterations[l] = config_.pyramid_iterations[static_cast<size_t>(l)];
  double pose[16];
  for (int k = 0; k < 16; ++k) pose[k] = T_volume_camera_(k / 4, k % 4);
  if (backend_->track_loop(loop, view, pose, red, have_level0_sums)) {  // the same loop as below
    for (int k = 0; k < 16; ++k) T_volume_camera_(k / 4, k % 4) = pose[k];
    for (int i = 0; i < Reduction::kSize; ++i) sums[i] = red.sums[i];
  } else {
    for (int level = kPyramidLevels - 1; level >= 0; --level) {
      for (int it = 0; it < loop.iterations[level]; ++it) {
        backend_->track(level, to_mat4f(T_volume_camera_), view, red);
        for (int i = 0; i < Reduction::kSize; ++i) sums[i] = red.sums[i];
        have_level0_sums = level == 0;
        Vector6d xi;
        if (!solve_icp_step(sums, xi)) break;
        T_volume_camera_ = se3_exp(xi) * T_volume_camera_;
        if (xi.norm() < loop.threshold) break;
      }
    }
  }
  if (!have_level0_sums) {  // no iteration at the finest level: evaluate the pose once
    backend_->track(0, to_mat4f(T_volume_camera_), view, red);
    for (int i = 0; i < Reduction::kSize; ++i) sums[i] = red.sums[i];
  }
  // Pose check (SLAMBench's checkPoseKernel): enough inliers and a small RMS residual.
  const double inliers = sums[Reduction::kInliers];
  const double rms = inliers > 0 ? std::sqrt(sums[Reduction::kErrorSquared] / inliers) : 1e30;
  const double fraction = inliers / static_cast<double>(setup_.compute.pixels());
  const bool ok = rms <= kMaxResidual && fraction >= kTrackThreshold && T_volume_camera_.allFinite();
  if (!ok) T_volume_camera_ = old_pose;
  return ok;
}

FrameOutcome Pipeline::process(const uint16_t* raw, size_t stride, float metres_per_unit,
                               const PhaseHooks& hooks) {
  FrameOutcome outcome;
  hooks.begin(kPreprocessing);
  backend_->preprocess(raw, stride, metres_per_unit);
  backend_->finish();
  hooks.end(kPreprocessing);

  hooks.begin(kTracking);
  backend_->build_pyramid();
  // The first frame defines the world: nothing to track against yet.
  if (have_reference_ && frame_ % config_.tracking_rate == 0) outcome.tracked = track();
  backend_->finish();
  hooks.end(kTracking);

  if ((outcome.tracked && frame_ % config_.integration_rate == 0) || frame_ <= 3) {
    hooks.begin(kIntegration);
    backend_->integrate(to_mat4f(T_volume_camera_));
    backend_->finish();
    hooks.end(kIntegration);
    outcome.integrated = true;
  }

  hooks.begin(kRaycasting);
  backend_->raycast(to_mat4f(T_volume_camera_));
  backend_->finish();
  hooks.end(kRaycasting);
  T_volume_reference_ = T_volume_camera_;
  have_reference_ = true;

  if (config_.render && frame_ % config_.rendering_rate == 0) {
    hooks.begin(kRendering);
    backend_->render(rendering_.data());
    hooks.end(kRendering);
    outcome.rendered = true;
  }
  ++frame_;
  return outcome;
}

}  // namespace slamperf::kfusion
