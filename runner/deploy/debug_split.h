// Splits the debug information of our own ELF files (runner, plugins) out of what goes to the
// board: the deployed copy keeps its symbol table and gains a .gnu_debuglink naming a
// `<name>.debug` file, which stays on the desktop in the optional debug bundle
// (docs/deploy.md, "Debug information").
#pragma once
#include <filesystem>
#include <string>

namespace slamperf::deploy {

// `<triplet>-objcopy` when it is on PATH (cross binutils understand the target's ELF), else
// `objcopy`.
std::string objcopy_for(const std::string& triplet);

// objcopy --only-keep-debug `elf` into `debug_file`. Throws UserError with objcopy's reason.
void write_debug_file(const std::string& objcopy, const std::filesystem::path& elf,
                      const std::filesystem::path& debug_file);

// Strips the debug sections of `elf` in place and links it to `debug_file` (its CRC; gdb and
// eu-stack look for a file of that name next to the binary or in .debug/ there).
void strip_to_debuglink(const std::string& objcopy, const std::filesystem::path& elf,
                        const std::filesystem::path& debug_file);

}  // namespace slamperf::deploy
