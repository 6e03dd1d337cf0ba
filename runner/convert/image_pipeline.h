// Decodes a list of image files in a pool of worker threads and hands the pixels to one
// consumer in list order, so conversion output is deterministic whatever the thread count.
// At most `window` decoded images are held at a time: memory stays bounded on long sequences.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "runner/convert/image_decoder.h"

namespace slamperf::convert {

struct ImageJob {
  uint16_t sensor_id = 0;
  int64_t timestamp_ns = 0;
  std::filesystem::path file;
  dataset::PixelFormat format = dataset::PixelFormat::None;
  ImageSize expected;   // 0x0 = any
  std::string origin;   // "rgb.txt:12", for messages
};

using ImageSink = std::function<void(const ImageJob& job, std::span<const uint8_t> pixels)>;

// threads = 0: one per online CPU. The first error (in list order) is rethrown on the calling
// thread after the workers have stopped; the sink is not called for later jobs.
void decode_in_order(const std::vector<ImageJob>& jobs, unsigned threads, const ImageSink& sink);

}  // namespace slamperf::convert
