#include "kfusion_algorithm.h"

#include "pose_math.h"
#include "surface_cloud.h"

#include "algorithms/common/ply/point_cloud_ply.h"

#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string>

namespace slamperf::kfusion {

KFusionAlgorithm::KFusionAlgorithm(Host host) : Algorithm(host) { declare_parameters(host); }

bool KFusionAlgorithm::init(std::span<const slamperf_sensor_info> sensors) {
  config_ = read_config(host());
  const slamperf_sensor_info* depth = nullptr;
  for (const auto& s : sensors)
    if (s.type == SLAMPERF_SENSOR_DEPTH) depth = &s;
  if (!depth) throw std::invalid_argument("KinectFusion needs a depth sensor");
  const slamperf_camera_info& cam = depth->camera;
  const std::string name = depth->name ? depth->name : "depth";
  if (cam.pixel_format != SLAMPERF_PIXEL_DEPTH_U16)
    throw std::invalid_argument("depth sensor '" + name + "' is not DEPTH_U16");
  if (!(cam.depth_scale > 0))
    throw std::invalid_argument("depth sensor '" + name + "' has no positive depth_scale");
  if (!(cam.fx > 0 && cam.fy > 0))
    throw std::invalid_argument("depth sensor '" + name + "' needs positive focal lengths");
  const int r = config_.compute_size_ratio;
  if (cam.width % static_cast<uint32_t>(r * 4) != 0 || cam.height % static_cast<uint32_t>(r * 4) != 0)
    throw std::invalid_argument("depth image " + std::to_string(cam.width) + "x" +
                                std::to_string(cam.height) + " is not divisible by 4 x compute-size-ratio " +
                                std::to_string(r));
  if (cam.distortion_model != SLAMPERF_DISTORTION_NONE)
    for (double d : cam.distortion)
      if (d != 0) {
        host().log(SLAMPERF_LOG_WARNING, "depth distortion is ignored (KinectFusion assumes a pinhole)");
        break;
      }
  depth_sensor_id_ = depth->id;
  input_ = {static_cast<int>(cam.width), static_cast<int>(cam.height)};
  metres_per_unit_ = static_cast<float>(1.0 / cam.depth_scale);
  for (int i = 0; i < 16; ++i) T_body_sensor_(i / 4, i % 4) = depth->T_body_sensor[i];
  depth_.assign(input_.pixels(), 0);

  BackendSetup setup;
  setup.input = input_;
  setup.ratio = r;
  setup.compute = {input_.width / r, input_.height / r};
  setup.k[0] = {static_cast<float>(cam.fx / r), static_cast<float>(cam.fy / r),
                static_cast<float>(cam.cx / r), static_cast<float>(cam.cy / r)};
  for (int l = 1; l < kPyramidLevels; ++l) setup.k[l] = setup.k[l - 1].half();
  for (int a = 0; a < 3; ++a) {
    setup.volume.res[a] = config_.volume_resolution[static_cast<size_t>(a)];
    setup.volume.dim[a] = config_.volume_size[static_cast<size_t>(a)];
  }
  setup.mu = config_.mu;
  pipeline_ = std::make_unique<Pipeline>(config_, setup, make_backend(setup));
  host().log(SLAMPERF_LOG_INFO, "kfusion back-end: " + pipeline_->backend().describe() + "; compute size " +
                                    std::to_string(setup.compute.width) + "x" + std::to_string(setup.compute.height));

  const char* names[kPhaseCount] = {"preprocessing", "tracking", "integration", "raycasting", "rendering"};
  for (int p = 0; p < kPhaseCount; ++p) {
    phase_ids_[p] = host().add_phase(names[p]);
    if (phase_ids_[p] < 0) throw std::runtime_error(std::string("cannot declare phase ") + names[p]);
  }
  const slamperf_host* raw = host().raw();
  const int32_t* ids = phase_ids_;
  hooks_.begin = [raw, ids](int p) { raw->phase_begin(raw, ids[p]); };
  hooks_.end = [raw, ids](int p) { raw->phase_end(raw, ids[p]); };
  return true;
}

bool KFusionAlgorithm::update_frame(const slamperf_frame& frame) {
  if (frame.sensor_id != depth_sensor_id_) return false;
  if (frame.width != static_cast<uint32_t>(input_.width) || frame.height != static_cast<uint32_t>(input_.height) ||
      frame.pixel_format != SLAMPERF_PIXEL_DEPTH_U16 || frame.stride_bytes < frame.width * 2 ||
      frame.size_bytes < static_cast<uint64_t>(frame.stride_bytes) * (frame.height - 1) + frame.width * 2u)
    throw std::invalid_argument("depth frame at t=" + std::to_string(frame.timestamp_ns) +
                                " ns does not match the sensor's size/format");
  const auto* src = static_cast<const uint8_t*>(frame.data);
  for (int y = 0; y < input_.height; ++y)
    std::memcpy(depth_.data() + static_cast<size_t>(y) * static_cast<size_t>(input_.width),
                src + static_cast<size_t>(y) * frame.stride_bytes, static_cast<size_t>(input_.width) * 2);
  depth_timestamp_ns_ = frame.timestamp_ns;
  return true;
}

bool KFusionAlgorithm::process_once() {
  last_ = pipeline_->process(depth_.data(), static_cast<size_t>(input_.width), metres_per_unit_, hooks_);
  return true;
}

bool KFusionAlgorithm::update_outputs(slamperf_outputs& outputs) {
  // World = body frame at the first frame: T_world_body = T_bs * T_c0_c * T_bs^-1.
  const Eigen::Matrix4d T_world_body =
      T_body_sensor_ * pipeline_->T_camera0_camera() * rigid_inverse(T_body_sensor_);
  for (int i = 0; i < 16; ++i) outputs.T_world_body[i] = T_world_body(i / 4, i % 4);
  outputs.timestamp_ns = depth_timestamp_ns_;
  outputs.tracking_status = last_.tracked ? SLAMPERF_TRACKING_OK : SLAMPERF_TRACKING_LOST;
  if (last_.rendered) {
    outputs.debug_rgb = pipeline_->rendering().data();
    outputs.debug_width = static_cast<uint32_t>(pipeline_->setup().compute.width);
    outputs.debug_height = static_cast<uint32_t>(pipeline_->setup().compute.height);
  }
  if (outputs.want_point_cloud) {
    std::vector<Voxel> volume(pipeline_->setup().volume.voxels());
    pipeline_->backend().read_volume(volume.data());
    const Eigen::Matrix4d T_world_volume =
        T_body_sensor_ * rigid_inverse(pipeline_->T_volume_camera0());
    cloud_ = extract_surface(volume, pipeline_->setup().volume, T_world_volume);
    outputs.points_xyz = cloud_.data();
    outputs.point_count = cloud_.size() / 3;
    const std::string dir = host().output_dir();
    if (!dir.empty()) ply::write_points(std::filesystem::path(dir) / config_.cloud_file, cloud_, "slamperf kfusion TSDF surface");
  }
  return true;
}

}  // namespace slamperf::kfusion
