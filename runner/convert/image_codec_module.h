// Opens images of the formats the runner's own readers do not decode (BMP, TIFF, PNM, ...)
// through the optional OpenCV codec module, a runtime module (common/runtime_module.h) loaded on
// first use; deploy bundles leave it out. Without it such files get a UserError that says what
// to do.
#pragma once

#include <filesystem>
#include <memory>
#include <string>

#include "runner/convert/image_source.h"

namespace slamperf::convert {

// nullptr when the module decodes nothing from `file`; throws UserError naming `file` (and
// `listed`, where it was listed) when the module is not there.
std::unique_ptr<ImageSource> open_with_codec_module(const std::filesystem::path& file, const std::string& listed);

}  // namespace slamperf::convert
