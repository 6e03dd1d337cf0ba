// Refusing to write an output over one of the command's own inputs (`convert ... -o rgb.txt`,
// `export-gt F -o F`): the comparison is by device and inode, so another name for the same
// file (a symlink, a hard link, "./F") is caught too.
#pragma once

#include <filesystem>
#include <span>

namespace slamperf {

// Throws UsageError "<output>: is the input <input> (same file); refusing to overwrite an input"
// when `output` exists and is the same file as one of `inputs`. Call it before writing anything.
// Inputs that do not exist are ignored.
void refuse_output_over_inputs(const std::filesystem::path& output,
                               std::span<const std::filesystem::path> inputs);

}  // namespace slamperf
