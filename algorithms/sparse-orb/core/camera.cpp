#include "camera.h"

namespace slamperf::sparse_orb {

Camera::Camera(int w, int h, double fx_, double fy_, double cx_, double cy_, double baseline_m,
               const LensModel& lens_model)
    : width(w), height(h), fx(fx_), fy(fy_), cx(cx_), cy(cy_), baseline(baseline_m), bf(fx_ * baseline_m),
      lens(lens_model) {}

void Camera::undistort(const std::vector<cv::KeyPoint>& keys, std::vector<cv::Point2f>& out) const {
  out.resize(keys.size());
  const bool distorted = lens.distorted();
  for (size_t i = 0; i < keys.size(); ++i) {
    out[i] = keys[i].pt;
    if (!distorted) continue;
    Eigen::Vector2d p;
    if (!lens.undistort({(keys[i].pt.x - cx) / fx, (keys[i].pt.y - cy) / fy}, p)) {
      out[i] = {-1.f, -1.f};
      continue;
    }
    out[i] = {static_cast<float>(fx * p.x() + cx), static_cast<float>(fy * p.y() + cy)};
  }
}

}  // namespace slamperf::sparse_orb
