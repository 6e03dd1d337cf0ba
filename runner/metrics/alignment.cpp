#include "runner/metrics/alignment.h"

#include "runner/common/error.h"
#include "runner/metrics/umeyama.h"

namespace slamperf::metrics {
namespace {

Eigen::Matrix3Xd positions(const Poses& poses) {
  Eigen::Matrix3Xd p(3, static_cast<Eigen::Index>(poses.size()));
  for (std::size_t i = 0; i < poses.size(); ++i)
    p.col(static_cast<Eigen::Index>(i)) = poses[i].translation();
  return p;
}

}  // namespace

AlignmentResult align_estimate(const Poses& ref, Poses& est, Align align) {
  SLAMPERF_CHECK(ref.size() == est.size() && !est.empty());
  AlignmentResult result;
  result.type = align;
  switch (align) {
    case Align::None:
      break;
    case Align::Origin: {
      const Eigen::Isometry3d to_ref_origin = ref.front() * est.front().inverse(Eigen::Isometry);
      for (auto& p : est) p = to_ref_origin * p;
      result.matrix = to_ref_origin.matrix();
      break;
    }
    case Align::SE3:
    case Align::Sim3:
    case Align::Scale: {
      const Similarity s = umeyama_alignment(positions(est), positions(ref), align != Align::SE3);
      result.scale = s.scale;
      if (align == Align::Scale) {
        for (auto& p : est) p.translation() *= s.scale;
        result.matrix.topLeftCorner<3, 3>() *= s.scale;
        break;
      }
      Eigen::Isometry3d rigid = Eigen::Isometry3d::Identity();
      rigid.linear() = s.rotation;
      rigid.translation() = s.translation;
      for (auto& p : est) {
        if (align == Align::Sim3) p.translation() *= s.scale;
        p = rigid * p;
      }
      result.matrix.topLeftCorner<3, 3>() = s.scale * s.rotation;
      result.matrix.topRightCorner<3, 1>() = s.translation;
      break;
    }
  }
  return result;
}

}  // namespace slamperf::metrics
