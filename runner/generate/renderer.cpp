#include "generate/renderer.h"

#include <algorithm>
#include <cmath>

namespace slamperf::generate {

void RenderedView::resize(int w, int h) {
  width = w;
  height = h;
  const auto n = static_cast<size_t>(w) * static_cast<size_t>(h);
  depth.resize(n);
  colour.resize(3 * n);
  incidence.resize(n);
}

void render_view(const Scene& scene, const PinholeCamera& camera,
                 const Eigen::Matrix3d& R_world_camera, const Eigen::Vector3d& p_world_camera,
                 RenderedView& out) {
  constexpr float kAmbient = 0.45f, kDiffuse = 0.55f;
  out.resize(camera.width, camera.height);
  const Eigen::Vector3d col_x = R_world_camera.col(0), col_y = R_world_camera.col(1),
                        col_z = R_world_camera.col(2);
  SurfaceHit hit;
  for (int v = 0; v < camera.height; ++v) {
    const Eigen::Vector3d row_dir = col_y * ((v - camera.cy) / camera.fy) + col_z;
    for (int u = 0; u < camera.width; ++u) {
      const size_t i = static_cast<size_t>(v) * static_cast<size_t>(camera.width) + static_cast<size_t>(u);
      const Eigen::Vector3d dir = row_dir + col_x * ((u - camera.cx) / camera.fx);
      if (!scene.intersect(p_world_camera, dir, hit)) {
        out.depth[i] = 0;
        out.incidence[i] = 0;
        out.colour[3 * i] = out.colour[3 * i + 1] = out.colour[3 * i + 2] = 0;
        continue;
      }
      const Eigen::Vector3d point = p_world_camera + hit.t * dir;
      const Eigen::Vector3d to_light = (scene.light_position() - point).normalized();
      const double lambert = std::max(0.0, hit.normal.dot(to_light));
      const float shade = 255.0f * (kAmbient + kDiffuse * static_cast<float>(lambert));
      const Rgb a = scene.albedo(hit);
      out.depth[i] = static_cast<float>(hit.t);
      out.incidence[i] = static_cast<float>(std::fabs(hit.normal.dot(dir)) / dir.norm());
      out.colour[3 * i] = a.r * shade;
      out.colour[3 * i + 1] = a.g * shade;
      out.colour[3 * i + 2] = a.b * shade;
    }
  }
}

}  // namespace slamperf::generate
