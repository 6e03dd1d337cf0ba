#include "runner/convert/euroc_sensor_yaml.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <vector>

#include "runner/common/error.h"

namespace slamperf::convert {
namespace fs = std::filesystem;
namespace {

[[noreturn]] void fail(const fs::path& file, const std::string& key, const std::string& why) {
  throw UserError(file.string() + ": " + key + ": " + why);
}

YAML::Node require(const YAML::Node& root, const fs::path& file, const std::string& key) {
  YAML::Node n = root[key];
  if (!n) fail(file, key, "missing");
  return n;
}

double number(const YAML::Node& n, const fs::path& file, const std::string& key) {
  try {
    double v = n.as<double>();
    if (!std::isfinite(v)) fail(file, key, "not a finite number");
    return v;
  } catch (const YAML::Exception&) {
    fail(file, key, "not a number");
  }
}

std::string text(const YAML::Node& n, const fs::path& file, const std::string& key) {
  if (!n.IsScalar()) fail(file, key, "expected a string");
  return n.Scalar();
}

std::vector<double> numbers(const YAML::Node& n, const fs::path& file, const std::string& key) {
  if (!n.IsSequence()) fail(file, key, "expected a list of numbers");
  std::vector<double> out;
  for (const auto& item : n) out.push_back(number(item, file, key));
  return out;
}

EurocSensorYaml parse_sensor(const YAML::Node& root, const fs::path& file, EurocSensorKind kind);

}  // namespace

EurocSensorYaml read_euroc_sensor_yaml(const fs::path& file, EurocSensorKind kind) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(file.string());
  } catch (const YAML::BadFile&) {
    throw UserError(file.string() + ": cannot open sensor.yaml");
  } catch (const YAML::Exception& e) {
    throw UserError(file.string() + ":" + std::to_string(e.mark.line + 1) + ": invalid YAML: " + e.msg);
  }
  if (!root.IsMap()) throw UserError(file.string() + ": not a sensor.yaml (expected a mapping)");
  try {
    return parse_sensor(root, file, kind);
  } catch (const YAML::Exception& e) {  // e.g. a subscript on a scalar where a map belongs
    throw UserError(file.string() + ":" + std::to_string(e.mark.line + 1) + ": unexpected structure: " + e.msg);
  }
}

namespace {

EurocSensorYaml parse_sensor(const YAML::Node& root, const fs::path& file, EurocSensorKind kind) {
  EurocSensorYaml s;
  const YAML::Node tbs = require(root, file, "T_BS");
  const std::vector<double> m = numbers(tbs["data"], file, "T_BS.data");
  if (m.size() != 16) fail(file, "T_BS.data", "expected 16 values, got " + std::to_string(m.size()));
  if (tbs["rows"] && tbs["cols"] &&
      (number(tbs["rows"], file, "T_BS.rows") != 4 || number(tbs["cols"], file, "T_BS.cols") != 4))
    fail(file, "T_BS", "expected a 4x4 matrix");
  for (size_t k = 0; k < 16; ++k) s.T_BS[k] = m[k];
  if (m[12] != 0 || m[13] != 0 || m[14] != 0 || m[15] != 1) fail(file, "T_BS", "last row is not 0 0 0 1");
  if (kind != EurocSensorKind::Other || root["rate_hz"])
    s.rate_hz = number(require(root, file, "rate_hz"), file, "rate_hz");

  if (kind == EurocSensorKind::Camera) {
    const std::vector<double> res = numbers(require(root, file, "resolution"), file, "resolution");
    if (res.size() != 2 || res[0] < 1 || res[1] < 1) fail(file, "resolution", "expected [width, height]");
    s.width = static_cast<uint32_t>(res[0]);
    s.height = static_cast<uint32_t>(res[1]);
    const std::string model = text(require(root, file, "camera_model"), file, "camera_model");
    if (model != "pinhole") fail(file, "camera_model", "'" + model + "' is not supported (pinhole)");
    const std::vector<double> k = numbers(require(root, file, "intrinsics"), file, "intrinsics");
    if (k.size() != 4) fail(file, "intrinsics", "expected [fu, fv, cu, cv]");
    s.fx = k[0], s.fy = k[1], s.cx = k[2], s.cy = k[3];
    const std::string dist = text(require(root, file, "distortion_model"), file, "distortion_model");
    const std::vector<double> d =
        numbers(require(root, file, "distortion_coefficients"), file, "distortion_coefficients");
    if (dist == "radial-tangential" || dist == "radtan") {
      if (d.size() != 4 && d.size() != 5)
        fail(file, "distortion_coefficients", "radial-tangential needs 4 or 5 values (k1 k2 p1 p2 [k3])");
      s.distortion = dataset::Distortion::RadTan;
    } else if (dist == "equidistant") {
      if (d.size() != 4) fail(file, "distortion_coefficients", "equidistant needs 4 values (k1 k2 k3 k4)");
      s.distortion = dataset::Distortion::Equidistant;
    } else {
      fail(file, "distortion_model", "'" + dist + "' is not supported (radial-tangential, equidistant)");
    }
    for (size_t i = 0; i < d.size(); ++i) s.distortion_coeffs[i] = d[i];
  } else if (kind == EurocSensorKind::Imu) {
    s.noise.gyro_noise_density = number(require(root, file, "gyroscope_noise_density"), file, "gyroscope_noise_density");
    s.noise.gyro_random_walk = number(require(root, file, "gyroscope_random_walk"), file, "gyroscope_random_walk");
    s.noise.accel_noise_density =
        number(require(root, file, "accelerometer_noise_density"), file, "accelerometer_noise_density");
    s.noise.accel_random_walk =
        number(require(root, file, "accelerometer_random_walk"), file, "accelerometer_random_walk");
  }
  return s;
}

}  // namespace
}  // namespace slamperf::convert
