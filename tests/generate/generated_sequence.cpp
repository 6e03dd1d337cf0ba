#include "tests/generate/generated_sequence.h"

#include <gtest/gtest.h>

namespace slamperf::generate::test {

GeneratorOptions small_options() {
  GeneratorOptions o;
  o.frames = 6;
  o.width = 160;
  o.height = 120;
  o.fx = o.fy = 131.25;
  o.cx = 79.5;
  o.cy = 59.5;
  o.gt_points = 0;
  return o;
}

Pose to_pose(const dataset::PoseSample& s) {
  const Eigen::Quaterniond q(s.q[3], s.q[0], s.q[1], s.q[2]);
  return {q.normalized().toRotationMatrix(), {s.t[0], s.t[1], s.t[2]}};
}

std::vector<std::vector<uint8_t>> frames_of_type(const dataset::Container& c, dataset::SensorType type,
                                                 size_t nth) {
  std::vector<std::vector<uint8_t>> out;
  const auto* sensor = c.find_sensor(type, nth);
  if (!sensor) {
    ADD_FAILURE() << "no sensor of type " << dataset::to_string(type);
    return out;
  }
  std::vector<uint8_t> scratch;
  for (uint32_t index : c.frames_of(sensor->id)) {
    auto bytes = c.read(index, scratch);
    out.emplace_back(bytes.begin(), bytes.end());
  }
  return out;
}

}  // namespace slamperf::generate::test
