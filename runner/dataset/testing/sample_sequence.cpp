#include "runner/dataset/testing/sample_sequence.h"

#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>

#include "runner/common/error.h"
#include "runner/dataset/payload_layout.h"

namespace slamperf::dataset::testing {

SensorDesc sample_sensor(SensorType type, uint32_t width, uint32_t height) {
  SensorDesc s;
  s.type = type;
  s.name = std::string(to_string(type)) + "0";
  s.rate_hz = type == SensorType::Imu || type == SensorType::Accelerometer ? 200.0 : 30.0;
  s.T_body_sensor = {0, -1, 0, 0.05, 1, 0, 0, -0.01, 0, 0, 1, 0.002, 0, 0, 0, 1};
  if (type == SensorType::Rgb || type == SensorType::Grey || type == SensorType::Depth) {
    s.camera.width = width;
    s.camera.height = height;
    s.camera.pixel_format = expected_pixel_format(type);
    s.camera.fx = 517.3;
    s.camera.fy = 516.5;
    s.camera.cx = 318.6;
    s.camera.cy = 255.3;
    s.camera.distortion = type == SensorType::Grey ? Distortion::Equidistant : Distortion::RadTan;
    s.camera.distortion_coeffs = {0.2624, -0.9531, -0.0054, 0.0026, 1.1633};
    if (type == SensorType::Depth) s.camera.depth_scale = 5000;
  }
  if (type == SensorType::Imu) s.imu = {1.6968e-4, 1.9393e-5, 2.0e-3, 3.0e-3};
  if (type == SensorType::Accelerometer) s.imu = {0, 0, 2.0e-3, 3.0e-3};
  return s;
}

std::vector<uint8_t> sample_payload(const SensorDesc& s, int k) {
  std::vector<uint8_t> out;
  switch (s.type) {
    case SensorType::Rgb:
    case SensorType::Grey: {
      // 4x4 blocks of one value: runs that any codec finds.
      out.resize(fixed_payload_size(s));
      const size_t bpp = bytes_per_pixel(s.camera.pixel_format);
      for (size_t i = 0; i < out.size(); ++i) {
        const size_t x = (i / bpp) % s.camera.width, y = (i / bpp) / s.camera.width;
        out[i] = static_cast<uint8_t>((x / 4 * 16 + y / 4 * 40 + static_cast<size_t>(k)) & 0xFF);
      }
      break;
    }
    case SensorType::Depth: {
      out.resize(fixed_payload_size(s));
      for (size_t i = 0; i < out.size() / 2; ++i) {
        uint16_t d = static_cast<uint16_t>(5000 + (i % s.camera.width) * 3 + static_cast<size_t>(k));
        if (i % 17 == 0) d = 0;  // holes, as real depth has
        std::memcpy(out.data() + 2 * i, &d, 2);
      }
      break;
    }
    case SensorType::Imu: {
      ImuSample imu{{0.01 * k, -0.02, 0.003}, {0.1, 9.81 + 0.001 * k, -0.2}};
      out.resize(sizeof imu);
      std::memcpy(out.data(), &imu, sizeof imu);
      break;
    }
    case SensorType::Accelerometer: {
      AccelSample accel{{0.1, 9.81 + 0.001 * k, -0.2}};
      out.resize(sizeof accel);
      std::memcpy(out.data(), &accel, sizeof accel);
      break;
    }
    case SensorType::GtTrajectory: {
      const double a = 0.05 * k;  // rotation about z, unit quaternion
      PoseSample p{{0.1 * k, -0.2, 1.5 + 0.01 * k}, {0, 0, std::sin(a / 2), std::cos(a / 2)}};
      out.resize(sizeof p);
      std::memcpy(out.data(), &p, sizeof p);
      break;
    }
    case SensorType::GtPointCloud: {
      std::vector<float> xyz;
      for (int i = 0; i < 40; ++i) {
        xyz.push_back(0.1f * static_cast<float>(i % 8));
        xyz.push_back(0.2f * static_cast<float>(i / 8));
        xyz.push_back(2.0f);
      }
      out.resize(xyz.size() * sizeof(float));
      std::memcpy(out.data(), xyz.data(), out.size());
      break;
    }
  }
  return out;
}

int64_t sample_timestamp(uint16_t id, int k) { return 1'500'000'000 + int64_t{k} * 33'333'333 + id; }

std::vector<SensorDesc> write_sample(const std::filesystem::path& path, const SampleSpec& spec) {
  ContainerWriter writer(path, spec.writer);
  std::vector<SensorDesc> sensors;
  for (SensorType type : spec.types) {
    SensorDesc s = sample_sensor(type, spec.width, spec.height);
    s.name = std::string(to_string(type)) + std::to_string(sensors.size());
    s.id = writer.add_sensor(s);
    sensors.push_back(s);
  }
  writer.set_metadata("source", "slamperf sample sequence");
  writer.set_metadata("frames", std::to_string(spec.frames));
  for (int k = 0; k < spec.frames; ++k)
    for (const SensorDesc& s : sensors) {
      if (s.type == SensorType::GtPointCloud && k > 0) continue;
      const int64_t t = s.type == SensorType::GtPointCloud ? 0 : sample_timestamp(s.id, k);
      writer.add_frame(s.id, t, sample_payload(s, k));
    }
  writer.finish();
  return sensors;
}

std::vector<uint8_t> read_bytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw UserError(path.string() + ": cannot open");
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_bytes(const std::filesystem::path& path, const std::vector<uint8_t>& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  if (!out) throw UserError(path.string() + ": write failed");
}

}  // namespace slamperf::dataset::testing
