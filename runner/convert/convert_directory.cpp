#include "runner/convert/convert_directory.h"

#include "runner/common/error.h"
#include "runner/convert/euroc_converter.h"
#include "runner/convert/iclnuim_converter.h"
#include "runner/convert/tum_converter.h"

namespace slamperf::convert {
namespace fs = std::filesystem;

const char* to_string(Layout layout) {
  switch (layout) {
    case Layout::Tum: return "tum";
    case Layout::IclNuim: return "iclnuim";
    case Layout::Euroc: return "euroc";
    case Layout::Unknown: break;
  }
  return "unknown";
}

Layout detect_layout(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return Layout::Unknown;
  if (fs::is_regular_file(dir / "cam0" / "data.csv", ec) || fs::is_regular_file(dir / "mav0" / "cam0" / "data.csv", ec))
    return Layout::Euroc;
  if (fs::is_regular_file(dir / "associations.txt", ec)) {
    for (const auto& entry : fs::directory_iterator(dir, ec))
      if (entry.path().filename().string().ends_with(".gt.freiburg")) return Layout::IclNuim;
  }
  if (fs::is_regular_file(dir / "rgb.txt", ec) && fs::is_regular_file(dir / "depth.txt", ec)) return Layout::Tum;
  return Layout::Unknown;
}

ConvertSummary convert_directory(const fs::path& dir, const fs::path& out, const ConvertOptions& options) {
  switch (detect_layout(dir)) {
    case Layout::Tum: return convert_tum(dir, out, options);
    case Layout::IclNuim: return convert_iclnuim(dir, out, options);
    case Layout::Euroc: return convert_euroc(dir, out, options);
    case Layout::Unknown: break;
  }
  std::error_code ec;
  if (!fs::exists(dir, ec)) throw UserError(dir.string() + ": no such file or directory");
  throw UserError(dir.string() +
                  ": not a known dataset layout (TUM RGB-D: rgb.txt + depth.txt; ICL-NUIM: associations.txt + "
                  "*.gt.freiburg; EuRoC: mav0/cam0/data.csv) nor a slamperf container");
}

}  // namespace slamperf::convert
