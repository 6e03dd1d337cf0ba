#include "stereo_rectifier.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <limits>
#include <stdexcept>

namespace slamperf::sparse_orb {
namespace {

constexpr double kMinBaseline = 1e-4;        // metres: below this the cameras coincide
constexpr double kMinBaselineAngleSin = 0.5;  // baseline at least 30 degrees off the viewing direction
constexpr double kMaxAxesAngleDeg = 45;       // optical axes at most this far apart
constexpr int kBorderSamples = 64;            // per image side, for the common pinhole

[[noreturn]] void refuse(const std::string& what) {
  throw std::invalid_argument("stereo rectification impossible: " + what);
}

void check_intrinsics(const CameraCalibration& c) {
  if (c.width <= 0 || c.height <= 0) refuse("camera '" + c.name + "' has no image size");
  if (!(std::isfinite(c.fx) && std::isfinite(c.fy) && c.fx > 0 && c.fy > 0))
    refuse("camera '" + c.name + "' needs finite positive focal lengths");
  if (!(std::isfinite(c.cx) && std::isfinite(c.cy))) refuse("camera '" + c.name + "' has a non-finite principal point");
  for (double k : c.lens.k)
    if (!std::isfinite(k)) refuse("camera '" + c.name + "' has non-finite distortion coefficients");
}

Eigen::Isometry3d rigid(const CameraCalibration& c) {
  const Eigen::Matrix4d& m = c.T_body_sensor;
  if (!m.allFinite()) refuse("camera '" + c.name + "': T_body_sensor is not finite");
  const Eigen::Matrix3d R = m.topLeftCorner<3, 3>();
  if (std::abs(m(3, 0)) + std::abs(m(3, 1)) + std::abs(m(3, 2)) + std::abs(m(3, 3) - 1) > 1e-9 ||
      (R.transpose() * R - Eigen::Matrix3d::Identity()).norm() > 1e-4 || R.determinant() < 0)
    refuse("camera '" + c.name + "': T_body_sensor is not a rigid motion (rotation and translation)");
  // Re-orthonormalise the rotation (calibration files carry a few digits only).
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::Quaterniond(R).normalized().toRotationMatrix();
  T.translation() = m.topRightCorner<3, 1>();
  return T;
}

Eigen::Vector2d normalised(const CameraCalibration& c, const Eigen::Vector2d& px) {
  return {(px.x() - c.cx) / c.fx, (px.y() - c.cy) / c.fy};
}

}  // namespace

StereoRectifier::StereoRectifier(const CameraCalibration& left, const CameraCalibration& right)
    : calib_{left, right} {
  check_intrinsics(left);
  check_intrinsics(right);
  const Eigen::Isometry3d T_b0 = rigid(left), T_b1 = rigid(right);
  const Eigen::Isometry3d T_01 = T_b0.inverse() * T_b1;  // right camera in the left one's frame
  const Eigen::Vector3d t = T_01.translation();
  const double baseline = t.norm();
  if (!(baseline >= kMinBaseline))
    refuse("cameras '" + left.name + "' and '" + right.name + "' are at the same position (baseline " +
           std::to_string(baseline) + " m)");
  const Eigen::Vector3d z0(0, 0, 1), z1 = T_01.linear() * Eigen::Vector3d(0, 0, 1);
  const double axes_deg = std::acos(std::clamp(z0.dot(z1), -1.0, 1.0)) * 180 / std::numbers::pi;
  if (axes_deg > kMaxAxesAngleDeg)
    refuse("the optical axes of '" + left.name + "' and '" + right.name + "' are " + std::to_string(axes_deg) +
           " degrees apart (at most 45)");
  // Rectified axes in the left camera's frame: x along the baseline, z nearest the mean viewing
  // direction, y completing the right-handed frame.
  const Eigen::Vector3d x = t / baseline;
  const Eigen::Vector3d y_raw = (z0 + z1).normalized().cross(x);
  if (y_raw.norm() < kMinBaselineAngleSin)
    refuse("the baseline between '" + left.name + "' and '" + right.name +
           "' lies within 30 degrees of the viewing direction: rows cannot be epipolar lines");
  const Eigen::Vector3d y = y_raw.normalized(), z = x.cross(y);
  Eigen::Matrix3d R_rect_left;
  R_rect_left.row(0) = x.transpose();
  R_rect_left.row(1) = y.transpose();
  R_rect_left.row(2) = z.transpose();
  R_[0] = R_rect_left;
  R_[1] = R_rect_left * T_01.linear();

  // The common pinhole: the largest centred rectangle of rectified normalised coordinates that
  // both images cover, bounded by the innermost points of each image's sides.
  double a_min = -std::numeric_limits<double>::infinity(), a_max = -a_min, b_min = a_min, b_max = a_max;
  for (int side = 0; side < 2; ++side) {
    const CameraCalibration& c = calib_[side];
    const double W = c.width - 1, H = c.height - 1;
    // A camera turned by half a turn in the rectified frame (the right one on the left) has
    // its left side on the rectified right.
    const bool flip_x = R_[side](0, 0) < 0, flip_y = R_[side](1, 1) < 0;
    for (int s = 0; s <= kBorderSamples; ++s) {
      const double f = static_cast<double>(s) / kBorderSamples;
      const Eigen::Vector2d samples[4] = {{0, f * H}, {W, f * H}, {f * W, 0}, {f * W, H}};
      for (int edge = 0; edge < 4; ++edge) {
        Eigen::Vector2d p;
        if (!c.lens.undistort(normalised(c, samples[edge]), p)) continue;
        const Eigen::Vector3d r = R_[side] * Eigen::Vector3d(p.x(), p.y(), 1);
        if (r.z() <= 0) continue;
        const double a = r.x() / r.z(), b = r.y() / r.z();
        if (edge == (flip_x ? 1 : 0)) a_min = std::max(a_min, a);
        if (edge == (flip_x ? 0 : 1)) a_max = std::min(a_max, a);
        if (edge == (flip_y ? 3 : 2)) b_min = std::max(b_min, b);
        if (edge == (flip_y ? 2 : 3)) b_max = std::min(b_max, b);
      }
    }
  }
  if (!(std::isfinite(a_min) && std::isfinite(a_max) && std::isfinite(b_min) && std::isfinite(b_max)) ||
      a_min >= a_max || b_min >= b_max)
    refuse("the images of '" + left.name + "' and '" + right.name + "' have no common part once rectified");
  const int W = left.width, H = left.height;
  // The larger of the two fits keeps the whole image inside both spans.
  const double focal = std::max((W - 1) / (a_max - a_min), (H - 1) / (b_max - b_min));
  const double cx = (W - 1) / 2.0 - focal * (a_min + a_max) / 2, cy = (H - 1) / 2.0 - focal * (b_min + b_max) / 2;
  camera_ = Camera(W, H, focal, focal, cx, cy, baseline);
  T_body_rectified_ = T_b0;
  T_body_rectified_.linear() = T_b0.linear() * R_rect_left.transpose();

  identity_ = true;
  for (int side = 0; side < 2; ++side) {
    const CameraCalibration& c = calib_[side];
    identity_ = identity_ && !c.lens.distorted() && R_[side].isIdentity(1e-12) && c.width == W &&
                c.height == H && std::abs(c.fx - focal) < 1e-9 && std::abs(c.fy - focal) < 1e-9 &&
                std::abs(c.cx - cx) < 1e-9 && std::abs(c.cy - cy) < 1e-9;
  }
  if (identity_) return;
  for (int side = 0; side < 2; ++side) {
    cv::Mat map(H, W, CV_32FC2);
    for (int v = 0; v < H; ++v)
      for (int u = 0; u < W; ++u) {
        Eigen::Vector2d px;
        if (!unrectify(side, {u, v}, px)) px = {-1e4, -1e4};  // outside: border value
        map.at<cv::Vec2f>(v, u) = {static_cast<float>(px.x()), static_cast<float>(px.y())};
      }
    cv::convertMaps(map, cv::noArray(), map_xy_[side], map_interp_[side], CV_16SC2);
  }
}

bool StereoRectifier::rectify(int side, const Eigen::Vector2d& pixel, Eigen::Vector2d& rectified) const {
  const CameraCalibration& c = calib_[side];
  Eigen::Vector2d p;
  if (!c.lens.undistort(normalised(c, pixel), p)) return false;
  const Eigen::Vector3d r = R_[side] * Eigen::Vector3d(p.x(), p.y(), 1);
  if (r.z() <= 0) return false;
  rectified = camera_.project(r);
  return true;
}

bool StereoRectifier::unrectify(int side, const Eigen::Vector2d& rectified, Eigen::Vector2d& pixel) const {
  const CameraCalibration& c = calib_[side];
  const Eigen::Vector3d ray((rectified.x() - camera_.cx) / camera_.fx, (rectified.y() - camera_.cy) / camera_.fy, 1);
  const Eigen::Vector3d r = R_[side].transpose() * ray;
  if (r.z() <= 0) return false;
  const Eigen::Vector2d d = c.lens.distort(r.head<2>() / r.z());
  pixel = {c.fx * d.x() + c.cx, c.fy * d.y() + c.cy};
  return true;
}

void StereoRectifier::rectify_image(int side, const cv::Mat& image, cv::Mat& out) const {
  if (identity_) {
    image.copyTo(out);
    return;
  }
  cv::remap(image, out, map_xy_[side], map_interp_[side], cv::INTER_LINEAR, cv::BORDER_CONSTANT);
}

}  // namespace slamperf::sparse_orb
