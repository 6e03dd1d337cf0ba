// libFuzzer entry: any byte string must either open as a container or be refused with a
// UserError; an opened one must validate and read every frame without crashing. Any other
// exception, sanitizer report or abort is a bug.
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "runner/common/error.h"
#include "runner/dataset/container.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  namespace ds = slamperf::dataset;
  try {
    auto c = ds::Container::open_buffer(std::vector<uint8_t>(data, data + size), "fuzz-input");
    (void)ds::validate(c);
    std::vector<uint8_t> scratch;
    for (size_t i = 0; i < c.frame_count(); ++i) {
      try {
        auto payload = c.read(i, scratch);
        if (payload.size() != c.frame(i).raw_size) std::abort();  // read() must honour the index
      } catch (const slamperf::UserError&) {
      }
    }
    try {
      (void)c.ground_truth();
    } catch (const slamperf::UserError&) {
    }
  } catch (const slamperf::UserError&) {
  }
  return 0;
}
