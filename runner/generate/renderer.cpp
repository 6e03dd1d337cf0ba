#include "runner/generate/renderer.h"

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

namespace {

constexpr int kTile = 16;  // pixels per side of a culling tile

// For each kTile x kTile tile, the objects whose projected bounds touch it. The bounding box
// is clipped at a near plane first (corners in front plus the edges' crossings of the plane),
// so the projected rectangle is conservative even for boxes reaching behind the camera.
std::vector<std::vector<uint16_t>> objects_per_tile(const Scene& scene, const PinholeCamera& camera,
                                                    const Eigen::Matrix3d& R_world_camera,
                                                    const Eigen::Vector3d& p_world_camera, int tiles_x,
                                                    int tiles_y) {
  std::vector<std::vector<uint16_t>> tiles(static_cast<size_t>(tiles_x * tiles_y));
  const Eigen::Matrix3d R_camera_world = R_world_camera.transpose();
  for (int object = 0; object < scene.object_count(); ++object) {
    Eigen::Vector3d lo, hi;
    scene.object_bounds(object, lo, hi);
    constexpr double kNear = 1e-3;
    Eigen::Vector3d corners[8];
    for (int k = 0; k < 8; ++k)
      corners[k] = R_camera_world * (Eigen::Vector3d{k & 1 ? hi.x() : lo.x(), k & 2 ? hi.y() : lo.y(),
                                                     k & 4 ? hi.z() : lo.z()} -
                                     p_world_camera);
    double u_min = 1e30, u_max = -1e30, v_min = 1e30, v_max = -1e30;
    bool any = false;
    auto add = [&](const Eigen::Vector3d& c) {
      const double u = camera.fx * c.x() / c.z() + camera.cx, v = camera.fy * c.y() / c.z() + camera.cy;
      u_min = std::min(u_min, u), u_max = std::max(u_max, u);
      v_min = std::min(v_min, v), v_max = std::max(v_max, v);
      any = true;
    };
    for (int k = 0; k < 8; ++k) {
      if (corners[k].z() >= kNear) add(corners[k]);
      for (int bit : {1, 2, 4}) {  // the 12 edges: k -> k | bit for each unset bit
        if (k & bit) continue;
        const Eigen::Vector3d &a = corners[k], &b = corners[k | bit];
        if ((a.z() < kNear) != (b.z() < kNear)) add(a + (kNear - a.z()) / (b.z() - a.z()) * (b - a));
      }
    }
    if (!any || u_max < -1 || v_max < -1 || u_min > camera.width || v_min > camera.height) continue;
    const int tx0 = std::clamp(static_cast<int>(std::floor((u_min - 1) / kTile)), 0, tiles_x - 1);
    const int tx1 = std::clamp(static_cast<int>(std::floor((u_max + 1) / kTile)), 0, tiles_x - 1);
    const int ty0 = std::clamp(static_cast<int>(std::floor((v_min - 1) / kTile)), 0, tiles_y - 1);
    const int ty1 = std::clamp(static_cast<int>(std::floor((v_max + 1) / kTile)), 0, tiles_y - 1);
    for (int ty = ty0; ty <= ty1; ++ty)
      for (int tx = tx0; tx <= tx1; ++tx)
        tiles[static_cast<size_t>(ty * tiles_x + tx)].push_back(static_cast<uint16_t>(object));
  }
  return tiles;
}

}  // namespace

void render_view(const Scene& scene, const PinholeCamera& camera,
                 const Eigen::Matrix3d& R_world_camera, const Eigen::Vector3d& p_world_camera,
                 RenderedView& out) {
  constexpr float kAmbient = 0.45f, kDiffuse = 0.55f;
  out.resize(camera.width, camera.height);
  const Eigen::Vector3d col_x = R_world_camera.col(0), col_y = R_world_camera.col(1),
                        col_z = R_world_camera.col(2);
  const int tiles_x = (camera.width + kTile - 1) / kTile, tiles_y = (camera.height + kTile - 1) / kTile;
  const auto tiles = objects_per_tile(scene, camera, R_world_camera, p_world_camera, tiles_x, tiles_y);
  SurfaceHit hit;
  for (int v = 0; v < camera.height; ++v) {
    const Eigen::Vector3d row_dir = col_y * ((v - camera.cy) / camera.fy) + col_z;
    for (int u = 0; u < camera.width; ++u) {
      const size_t i = static_cast<size_t>(v) * static_cast<size_t>(camera.width) + static_cast<size_t>(u);
      const Eigen::Vector3d dir = row_dir + col_x * ((u - camera.cx) / camera.fx);
      const auto& candidates = tiles[static_cast<size_t>((v / kTile) * tiles_x + u / kTile)];
      if (!scene.intersect(p_world_camera, dir, candidates, hit)) {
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
