// A relocatable bundle of one build for a board: everything `slamperf run` needs there, in one
// folder that works wherever it is copied to (docs/deploy.md):
//   bin/slamperf        launcher (POSIX sh): starts the runner with the bundled loader
//   libexec/slamperf    the runner (RUNPATH $ORIGIN/../lib)
//   plugins/lib*.so     the algorithm plugins (RUNPATH $ORIGIN/../lib)
//   lib/slamperf/*.so   runtime modules the runner loads when a command needs them (libpapi's)
//   lib/                every shared library they need, glibc and its loader included
//   BUNDLE.json         architecture, board, hash of all the files above, the libraries
// Our own files go without their debug information, which stays on the desktop in the debug
// bundle beside it (debug_split.h).
// The launcher runs lib/<loader> --library-path lib, so the board's own glibc and libraries
// (Debian 12's glibc 2.36 is newer than many board images') are never mixed in.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace slamperf::deploy {

// A build's outputs (from <build>/slamperf-bundle.txt, written by cmake/SlamperfBundle.cmake).
struct BuildOutputs {
  std::filesystem::path build_dir;
  std::string triplet;              // "aarch64-linux-gnu"
  std::filesystem::path sysroot;    // "/" for a native build
  std::filesystem::path runner;
  std::vector<std::filesystem::path> plugins;
  std::vector<std::filesystem::path> modules;  // runtime modules, staged into module_dir
  std::string module_dir;                       // "lib/slamperf", relative to the bundle
  std::string architecture;         // of the runner: "aarch64", "armhf", "x86_64"
};

// Throws UserError when the build folder has no slamperf-bundle.txt or its outputs are missing.
BuildOutputs read_build_outputs(const std::filesystem::path& build_dir);

struct Bundle {
  std::filesystem::path dir;
  std::string hash;                 // SHA-256 over the sorted (path, file SHA-256) list
  std::string architecture;
  std::string loader;               // file name in lib/, e.g. "ld-linux-aarch64.so.1"
  uint64_t bytes = 0;
  size_t files = 0;
  std::filesystem::path debug_dir;  // debug_bundle_dir(dir): never copied to the board
  uint64_t debug_bytes = 0;
  nlohmann::json info;              // the content of BUNDLE.json
};

// Assembles (or updates) the bundle in out_dir. Files whose content did not change keep their
// modification time, so rsync copies only what changed.
Bundle assemble_bundle(const BuildOutputs& build, const std::filesystem::path& out_dir, const std::string& board);

// The optional debug bundle beside `out_dir` (`<out_dir>.debug`): the debug information of
// libexec/slamperf and plugins/*.so as libexec/slamperf.debug, plugins/<name>.so.debug.
std::filesystem::path debug_bundle_dir(const std::filesystem::path& out_dir);

// The launcher script for a loader file name.
std::string launcher_script(const std::string& loader);

// Finds a library by soname under a root file system as the target's loader would (the
// triplet's lib dirs, the root's ld.so.conf.d, then one level of subfolders such as blas/),
// following symlinks inside the root. Empty when not found.
std::filesystem::path find_library(const std::filesystem::path& root, const std::string& triplet,
                                   const std::string& soname, const std::vector<std::filesystem::path>& extra_dirs);

}  // namespace slamperf::deploy
