// What the bundle assembler needs to know of an ELF file of any architecture: its machine, its
// program interpreter (the loader) and the shared libraries it needs. The header is read
// directly; the dynamic section through patchelf, which reads every architecture.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

namespace slamperf::deploy {

// "aarch64", "armhf", "x86_64", or "EM_<n>" for anything else. Throws UserError naming the
// file when it is not a little-endian ELF file.
std::string elf_architecture(const std::filesystem::path& file);

// DT_NEEDED entries, in order (patchelf --print-needed).
std::vector<std::string> elf_needed(const std::filesystem::path& file);
// PT_INTERP, e.g. "/lib/ld-linux-aarch64.so.1"; empty for a shared library without one.
std::string elf_interpreter(const std::filesystem::path& file);
// Sets DT_RUNPATH (patchelf --set-rpath).
void elf_set_runpath(const std::filesystem::path& file, const std::string& runpath);

// What `uname -m` says on boards that run this architecture's userland.
bool machine_runs(const std::string& uname_m, const std::string& architecture);

}  // namespace slamperf::deploy
