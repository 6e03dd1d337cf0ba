// One measured rail: where its value comes from, what the value means, how often it changes.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "power/sysfs/sysfs_file.h"

namespace slamperf::power {

enum class ReadingKind {
  power_w,   // averaged power over the sensor's conversion window (INA231, INA3221)
  energy_j,  // cumulative energy counter (RAPL energy_uj, hwmon energy*_input)
};

// How a rail's samples become energy (docs/power.md, energy per frame).
enum class Reconstruction {
  held_backward,  // each new value is the mean over the window that ended at its timestamp
  trapezoid,      // near-instantaneous readings: linear between samples
  counter,        // difference the counter, with wrap-around
};

// What a reader yields per sample; the sampler stores value in watts or joules.
class RailReader {
 public:
  virtual ~RailReader() = default;
  virtual ReadStatus read(double& value) = 0;
};

// value = scale * file (one file), or scale * file_a * file_b (voltage x current).
class SysfsRailReader final : public RailReader {
 public:
  SysfsRailReader(std::vector<HeldFile> files, double scale);
  ReadStatus read(double& value) override;

 private:
  std::vector<HeldFile> files_;
  double scale_;
};

struct RailSensor {
  std::string rail;      // the board's own name: "A15", "VDD_IN", "package-0"
  std::string driver;    // the SensorBackend that found it: "ina231-vendor", "powercap", ...
  std::string location;  // sysfs directory it was found in (relative to the root)
  std::string parent;    // parent rail when it is a sub-rail ("" if none)
  ReadingKind kind = ReadingKind::power_w;
  Reconstruction reconstruction = Reconstruction::held_backward;
  double period_s = 0;        // sensor refresh period
  double wrap_range = 0;      // counter range in joules (0: no wrap)
  std::unique_ptr<RailReader> reader;
};

}  // namespace slamperf::power
