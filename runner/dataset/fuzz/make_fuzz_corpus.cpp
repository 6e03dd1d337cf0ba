// Writes the fuzzer's seed corpus: small valid containers of every sensor type, alone and
// together, uncompressed and with each codec. Usage: make_fuzz_corpus <output-dir>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <string>

#include "runner/dataset/testing/sample_sequence.h"

int main(int argc, char** argv) {
  namespace ds = slamperf::dataset;
  namespace dt = slamperf::dataset::testing;
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_fuzz_corpus <output-dir>\n");
    return 2;
  }
  try {
    const std::filesystem::path dir = argv[1];
    std::filesystem::create_directories(dir);
    int n = 0;
    for (auto codec : {ds::Compression::None, ds::Compression::Lz4, ds::Compression::Zstd}) {
      dt::SampleSpec spec;
      spec.frames = 2;
      spec.width = 8;
      spec.height = 6;
      spec.writer.compression = codec;
      dt::write_sample(dir / ("all-" + std::string(ds::to_string(codec)) + ".spseq"), spec);
      ++n;
      for (ds::SensorType type : dt::kAllSensorTypes) {
        spec.types = {type};
        dt::write_sample(dir / (std::string(ds::to_string(type)) + "-" + ds::to_string(codec) + ".spseq"), spec);
        ++n;
      }
    }
    std::printf("%d seed containers written to %s\n", n, dir.c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "make_fuzz_corpus: %s\n", e.what());
    return 1;
  }
}
