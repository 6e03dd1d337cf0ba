#include "runner/common/output_guard.h"

#include <sys/stat.h>

#include "runner/common/error.h"
#include "runner/common/printable.h"

namespace slamperf {

void refuse_output_over_inputs(const std::filesystem::path& output,
                               std::span<const std::filesystem::path> inputs) {
  struct stat out {};
  // stat() follows symlinks: writing through a link to an input would replace the input.
  if (::stat(output.c_str(), &out) != 0) return;  // not there yet: nothing to overwrite
  for (const auto& input : inputs) {
    struct stat in {};
    if (::stat(input.c_str(), &in) != 0) continue;
    if (in.st_dev == out.st_dev && in.st_ino == out.st_ino)
      throw UsageError(printable(output.string()) + ": is the input " + printable(input.string()) +
                       " (same file); refusing to overwrite an input");
  }
}

}  // namespace slamperf
