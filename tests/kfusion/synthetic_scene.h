// A synthetic RGB-D test world for KinectFusion: a furnished room rendered into exact or
// Kinect-noise depth images along a smooth, loop-free sweep, with the ground-truth poses and
// an analytic distance-to-surface for judging the reconstructed cloud.
#pragma once

#include <slamperf/plugin.h>

#include <Eigen/Core>
#include <Eigen/StdVector>

#include <cstdint>
#include <vector>

namespace slamperf::test {

struct SceneCamera {
  int width = 320;
  int height = 240;
  double fx = 262.5, fy = 262.5, cx = 159.5, cy = 119.5;
  double depth_scale = 5000;  // raw units per metre (TUM's PNG convention)
};

struct SyntheticSequence {
  SceneCamera camera;
  // T_world_camera per frame, world = first camera frame (so poses[0] is the identity).
  std::vector<Eigen::Matrix4d, Eigen::aligned_allocator<Eigen::Matrix4d>> poses;
  std::vector<std::vector<uint16_t>> depth;  // raw units, row-major
  std::vector<int64_t> timestamps_ns;        // 30 Hz
  Eigen::Matrix4d T_room_world;              // where the first camera stands in the room
};

struct SequenceOptions {
  int frames = 300;
  bool kinect_noise = false;
  uint32_t seed = 7;
  double sweep_fraction = 1.0;  // share of the full sweep the frames cover
  SceneCamera camera;
};

SyntheticSequence make_room_sequence(const SequenceOptions& options);

// Unsigned distance (metres) from a point in world coordinates to the nearest scene surface.
double distance_to_scene(const SyntheticSequence& seq, const Eigen::Vector3d& p_world);

// The depth sensor description of a sequence (sensor id 1).
slamperf_sensor_info depth_sensor_info(const SceneCamera& camera);
slamperf_frame depth_frame(const SyntheticSequence& seq, size_t index);

}  // namespace slamperf::test
