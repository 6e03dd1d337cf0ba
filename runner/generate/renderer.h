// Exact ray casting of the scene into a pinhole camera (no distortion).
//
// One ray per pixel centre through (u, v); the ray direction is R * ((u-cx)/fx, (v-cy)/fy, 1),
// so the ray parameter of the hit is the depth z along the optical axis directly.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "runner/generate/scene.h"

namespace slamperf::generate {

struct PinholeCamera {
  int width = 0, height = 0;
  double fx = 0, fy = 0, cx = 0, cy = 0;
};

// Noise-free per-pixel render, row-major.
struct RenderedView {
  int width = 0, height = 0;
  std::vector<float> depth;      // z along the optical axis (m); 0 where no surface was hit
  std::vector<float> colour;     // r g b per pixel, 0..255 (shaded albedo)
  std::vector<float> incidence;  // cosine between the view ray and the surface normal (0..1)
  void resize(int w, int h);
};

// Lambertian shading: ambient + diffuse from the scene's point light (no shadows), so a
// surface point has the same brightness from every viewpoint.
void render_view(const Scene& scene, const PinholeCamera& camera,
                 const Eigen::Matrix3d& R_world_camera, const Eigen::Vector3d& p_world_camera,
                 RenderedView& out);

}  // namespace slamperf::generate
