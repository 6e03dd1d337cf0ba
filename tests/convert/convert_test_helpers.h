// Helpers of the converter tests: reading back a container's sensors and frames, building small
// dataset layouts from the real sample frames.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "runner/convert/convert_options.h"
#include "runner/dataset/container.h"

namespace slamperf::convert::test {

// The sensor called `name`; fails the test (and returns nullptr) if absent.
const dataset::SensorDesc* sensor_named(const dataset::Container& c, const std::string& name);
std::vector<int64_t> timestamps_of(const dataset::Container& c, const std::string& name);
// Decoded payload of the n-th frame of the sensor.
std::vector<uint8_t> payload_of(const dataset::Container& c, const std::string& name, size_t nth);

// Pixels of an image file in the container's layout (RGB order for colour), via OpenCV.
std::vector<uint8_t> reference_pixels(const std::filesystem::path& file, dataset::PixelFormat format);

// Options that collect warnings instead of printing them.
ConvertOptions collecting_options(std::vector<std::string>& warnings);

// The message of the UserError `f` throws, or "(no error)".
std::string error_of(const std::function<void()>& f);

void write_text(const std::filesystem::path& p, const std::string& text);

// ../shared/data/tum_single_frame colour and depth PNGs.
std::filesystem::path tum_color_png();
std::filesystem::path tum_depth_png();

}  // namespace slamperf::convert::test
