// `slamperf deploy --board NAME --host user@host[:port]`: builds the cross build of the board's
// architecture (or takes --build-dir), assembles the relocatable bundle and copies it to the
// board with rsync, only what changed (docs/deploy.md).
#include <boost/program_options.hpp>
#include <cstdio>
#include <thread>

#include "boards/profile/board_profile.h"
#include "runner/cli/command_registry.h"
#include "runner/common/error.h"
#include "runner/deploy/board_deploy.h"
#include "runner/deploy/bundle_assembler.h"
#include "runner/deploy/process.h"
#include "runner/deploy/remote_shell.h"

namespace po = boost::program_options;
namespace fs = std::filesystem;

namespace {

void build_step(const std::vector<std::string>& argv, const std::string& what) {
  std::fprintf(stderr, "slamperf deploy: %s\n", what.c_str());
  int code = slamperf::deploy::run_process_streamed(argv, [](pid_t) {});
  if (code == 127) throw slamperf::UserError("cmake not found (scripts/install-deps.sh installs it)");
  if (code != 0) throw slamperf::UserError(what + " failed (exit " + std::to_string(code) + "); see the output above");
}

int run_deploy(slamperf::cli::Invocation& command) {
  command.usage("--board NAME --host user@host[:port] [options]");
  std::string board_name, host, identity, dest, build_dir, preset, bundle_dir, source;
  bool no_build = false;
  command.add_options()
      ("board", po::value(&board_name)->required(), "board profile (slamperf boards list): picks the architecture")
      ("host", po::value(&host)->required(), "the board: user@host[:port] (your ssh config, agent and ProxyJump apply)")
      ("identity", po::value(&identity), "ssh private key (default: agent / ssh config)")
      ("dest", po::value(&dest)->default_value("slamperf"), "folder on the board (relative to the login's home)")
      ("build-dir", po::value(&build_dir), "take this build (default: <source>/build/<preset>)")
      ("preset", po::value(&preset), "CMake preset to build (default: aarch64 or armhf from the board, host for linux-host)")
      ("no-build", po::bool_switch(&no_build), "do not (re)build; take the build folder as it is")
      ("bundle-dir", po::value(&bundle_dir), "where to assemble the bundle (default: <build>/bundle)")
      ("source", po::value(&source)->default_value(SLAMPERF_SOURCE_DIR), "the slamperf source tree to build");
  if (!command.parse()) return 0;
  const auto& vm = command.vm();
  const auto& profile = slamperf::boards::find_profile(board_name);
  auto target = slamperf::deploy::parse_remote_target(host, identity);
  if (preset.empty()) preset = profile.arch.empty() ? "host" : profile.arch;
  if (build_dir.empty()) build_dir = (fs::path(source) / "build" / preset).string();

  if (!no_build) {
    if (!fs::exists(fs::path(build_dir) / "CMakeCache.txt")) {
      if (vm.count("build-dir"))
        throw slamperf::UserError("'" + build_dir + "' is not a configured build folder (configure it, or leave out --build-dir)");
      build_step({"cmake", "-S", source, "--preset", preset}, "configuring preset " + preset);
    }
    build_step({"cmake", "--build", build_dir, "--target", "bundle-contents", "-j",
                std::to_string(std::max(1u, std::thread::hardware_concurrency()))},
               "building the runner and plugins in " + build_dir);
  }
  auto outputs = slamperf::deploy::read_build_outputs(build_dir);
  if (!profile.arch.empty() && outputs.architecture != profile.arch)
    throw slamperf::UserError("the build in " + build_dir + " is " + outputs.architecture + " but " + board_name +
                              " runs " + profile.arch + " (use --preset " + profile.arch + " or its build folder)");
  const fs::path staging = bundle_dir.empty() ? fs::path(build_dir) / "bundle" : fs::path(bundle_dir);
  auto bundle = slamperf::deploy::assemble_bundle(outputs, staging, board_name);
  std::fprintf(stderr, "slamperf deploy: bundle %s: %zu files, %.1f MB, %s, glibc %s (%s)\n", bundle.hash.substr(0, 12).c_str(),
               bundle.files, static_cast<double>(bundle.bytes) / 1e6, bundle.architecture.c_str(),
               bundle.info["glibc"].get<std::string>().c_str(), staging.c_str());
  std::fprintf(stderr, "slamperf deploy: debug information (stays here): %.1f MB in %s\n",
               static_cast<double>(bundle.debug_bytes) / 1e6, bundle.debug_dir.c_str());
  slamperf::deploy::SharedConnection connection(target);
  auto result = slamperf::deploy::deploy_bundle(target, bundle, dest);
  std::printf("%s bundle %s to %s:%s (%s, Linux %s%s)\n", result.up_to_date ? "already up to date:" : "deployed",
              bundle.hash.substr(0, 12).c_str(), target.display().c_str(),
              dest.c_str(), result.facts.machine.c_str(), result.facts.kernel.c_str(),
              result.emulated ? ", running the bundle under emulation" : "");
  std::printf("on the board: %s\n", result.version_line.c_str());
  std::printf("run there with: slamperf remote --host %s%s -- run -i <dataset> -a <algorithm>\n", host.c_str(),
              dest == "slamperf" ? "" : (" --dest " + dest).c_str());
  return 0;
}

}  // namespace

SLAMPERF_COMMAND("deploy", "build, bundle and copy slamperf to a board over ssh (rsync)", run_deploy);
