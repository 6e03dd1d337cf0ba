#include "runner/deploy/elf_info.h"

#include <cstdint>
#include <cstring>
#include <fstream>

#include "runner/common/error.h"
#include "runner/deploy/process.h"

namespace fs = std::filesystem;

namespace slamperf::deploy {
namespace {

std::string patchelf(const std::vector<std::string>& args, const fs::path& file) {
  std::vector<std::string> argv{"patchelf"};
  argv.insert(argv.end(), args.begin(), args.end());
  argv.push_back(file.string());
  ProcessResult r = run_process(argv);
  if (r.exit_code == 127) throw UserError("patchelf not found (install it: apt-get install patchelf)");
  if (r.exit_code != 0) throw UserError("patchelf " + args.front() + " " + file.string() + ": " + last_line(r.err));
  return r.out;
}

}  // namespace

std::string elf_architecture(const fs::path& file) {
  unsigned char h[20] = {};
  std::ifstream in(file, std::ios::binary);
  if (!in.read(reinterpret_cast<char*>(h), sizeof h) || std::memcmp(h, "\x7f" "ELF", 4) != 0)
    throw UserError(file.string() + ": not an ELF file");
  if (h[5] != 1) throw UserError(file.string() + ": big-endian ELF files are not supported");
  const uint16_t machine = static_cast<uint16_t>(h[18] | (h[19] << 8));
  switch (machine) {
    case 183: return "aarch64";   // EM_AARCH64
    case 40: return "armhf";      // EM_ARM (Debian's armhf: EABI5, hard float)
    case 62: return "x86_64";     // EM_X86_64
    default: return "EM_" + std::to_string(machine);
  }
}

std::vector<std::string> elf_needed(const fs::path& file) {
  return split_lines(patchelf({"--print-needed"}, file));
}

std::string elf_interpreter(const fs::path& file) {
  std::vector<std::string> argv{"patchelf", "--print-interpreter", file.string()};
  ProcessResult r = run_process(argv);
  if (r.exit_code == 127) throw UserError("patchelf not found (install it: apt-get install patchelf)");
  if (r.exit_code != 0) return {};  // a shared library has no PT_INTERP
  std::string s = r.out;
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
  return s;
}

void elf_set_runpath(const fs::path& file, const std::string& runpath) {
  patchelf({"--set-rpath", runpath}, file);
}

bool machine_runs(const std::string& m, const std::string& architecture) {
  if (architecture == "aarch64") return m == "aarch64" || m == "arm64";
  // 64-bit ARM kernels run 32-bit userlands (Jetson TK1-era images, ODROID-N2 armhf images).
  if (architecture == "armhf") return m.rfind("armv7", 0) == 0 || m == "armv8l" || m == "aarch64" || m == "arm64";
  return m == architecture;
}

}  // namespace slamperf::deploy
