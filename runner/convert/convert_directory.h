// Recognises a dataset directory's layout and converts it with the matching converter.
// Used by `slamperf run -i <directory>` so users can benchmark a downloaded dataset directly.
#pragma once

#include <filesystem>

#include "runner/convert/convert_options.h"

namespace slamperf::convert {

enum class Layout { Tum, IclNuim, Euroc, Unknown };
const char* to_string(Layout layout);  // "tum", "iclnuim", "euroc", "unknown"

// Looks only at file names (cheap):
//   Euroc:   <dir>/cam0/data.csv, or <dir>/mav0/cam0/data.csv (the mav0 parent is accepted);
//   IclNuim: <dir>/associations.txt and a *.gt.freiburg file;
//   Tum:     <dir>/rgb.txt and <dir>/depth.txt.
Layout detect_layout(const std::filesystem::path& dir);

// Converts `dir` into the container `out`. Throws UserError naming the directory when it is
// none of the known layouts (or does not exist), and whatever the converter throws.
ConvertSummary convert_directory(const std::filesystem::path& dir, const std::filesystem::path& out,
                                 const ConvertOptions& options);

}  // namespace slamperf::convert
