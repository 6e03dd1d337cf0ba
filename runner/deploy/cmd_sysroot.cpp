// `slamperf sysroot pull --host user@board[:port] -o DIR [--identity KEY]`: a board's own
// libraries and headers as a cross-build sysroot (cmake --preset aarch64 -DSLAMPERF_SYSROOT=DIR).
#include <boost/program_options.hpp>
#include <cstdio>

#include "runner/cli/command_registry.h"
#include "runner/common/error.h"
#include "runner/deploy/sysroot_pull.h"

namespace po = boost::program_options;

namespace {

int run_sysroot_pull(slamperf::cli::Invocation& command) {
  command.usage("--host user@board[:port] -o DIR [--identity KEY] [--remote-root DIR]");
  std::string host, out, identity, remote_root;
  command.add_options()
      ("host", po::value(&host)->required(), "the board: user@host[:port] (your ssh config applies)")
      ("output,o", po::value(&out)->required(), "folder to create or update")
      ("identity", po::value(&identity), "ssh private key (default: agent / ssh config)")
      ("remote-root", po::value(&remote_root)->default_value("/"), "the board's root on the remote machine");
  if (!command.parse()) return 0;
  auto board = slamperf::deploy::parse_remote_target(host, identity);
  auto r = slamperf::deploy::pull_sysroot(board, out, remote_root);
  std::printf("sysroot of %s in %s (%d absolute symlinks made relative)%s\n", board.display().c_str(), out.c_str(),
              r.symlinks_rewritten, r.partial ? "; some root-only files were not readable" : "");
  std::printf("use it with: cmake --preset aarch64 -DSLAMPERF_SYSROOT=%s   (or --preset armhf)\n", out.c_str());
  return 0;
}

}  // namespace

SLAMPERF_COMMAND_GROUP("sysroot", "copy a board's libraries and headers for cross builds (sysroot pull)", nullptr,
                       {"pull", "copy the board's libraries and headers into a local folder", run_sysroot_pull});
