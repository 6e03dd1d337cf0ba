#include "runner/generate/frame_synthesis.h"

#include "runner/generate/hash_random.h"

namespace slamperf::generate {
namespace {
constexpr double kRgbNoiseSigma = 2.0;  // grey levels, "kinect" noise only
}

uint64_t noise_key(uint64_t seed, NoiseStream stream, uint64_t frame) {
  return hash_combine(hash_combine(seed, static_cast<uint64_t>(stream)), frame);
}

FrameSynthesizer::FrameSynthesizer(const GeneratorOptions& options, const Scene& scene,
                                   const Trajectory& trajectory)
    : options_(options), scene_(scene), trajectory_(trajectory), noisy_(options.noise == "kinect") {
  camera_ = {options.width, options.height, options.fx, options.fy, options.cx, options.cy};
  depth_model_.scale = options.depth_scale;
  depth_model_.min_depth_m = options.min_depth_m;
  depth_model_.max_depth_m = options.max_depth_m;
  depth_model_.kinect_noise = noisy_;
  depth_model_.focal_px = options.fx;
}

void FrameSynthesizer::synthesize(int frame_index, FrameImages& out) const {
  const auto frame = static_cast<uint64_t>(frame_index);
  const double t = static_cast<double>(frame_timestamp_ns(options_, frame_index)) * 1e-9;
  out.state = trajectory_.at(t);
  const double sigma = noisy_ ? kRgbNoiseSigma : 0.0;
  render_view(scene_, camera_, out.state.R_world_body, out.state.p_world, out.view0);
  encode_rgb(out.view0, sigma, noise_key(options_.seed, NoiseStream::Rgb, frame), out.rgb);
  encode_depth(out.view0, depth_model_, noise_key(options_.seed, NoiseStream::Depth, frame), out.depth);
  if (options_.stereo) {
    encode_grey(out.view0, sigma, noise_key(options_.seed, NoiseStream::Grey0, frame), out.grey0);
    const Eigen::Vector3d p_cam1 = out.state.p_world + out.state.R_world_body * stereo_offset();
    render_view(scene_, camera_, out.state.R_world_body, p_cam1, out.view1);
    encode_grey(out.view1, sigma, noise_key(options_.seed, NoiseStream::Grey1, frame), out.grey1);
  }
}

}  // namespace slamperf::generate
