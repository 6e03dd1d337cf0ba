#include "power/sensor/rail_sensor.h"

namespace slamperf::power {

SysfsRailReader::SysfsRailReader(std::vector<HeldFile> files, double scale)
    : files_(std::move(files)), scale_(scale) {}

ReadStatus SysfsRailReader::read(double& value) {
  double product = scale_;
  for (const auto& f : files_) {
    double v = 0;
    ReadStatus s = f.read(v);
    if (s != ReadStatus::ok) return s;
    product *= v;
  }
  value = product;
  return ReadStatus::ok;
}

}  // namespace slamperf::power
