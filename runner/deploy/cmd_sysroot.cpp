// `slamperf sysroot pull --host user@board[:port] -o DIR [--identity KEY]`: a board's own
// libraries and headers as a cross-build sysroot (cmake --preset aarch64 -DSLAMPERF_SYSROOT=DIR).
#include <boost/program_options.hpp>
#include <cstdio>
#include <iostream>

#include "cli/command_registry.h"
#include "common/error.h"
#include "deploy/sysroot_pull.h"

namespace po = boost::program_options;

namespace {

int run_sysroot(const slamperf::cli::Args& args) {
  if (args.size() < 2 || args[1] == "--help" || args[1] == "-h") {
    std::printf("usage: slamperf sysroot pull --host user@board[:port] -o DIR [--identity KEY] [--remote-root DIR]\n");
    return args.size() < 2 ? 2 : 0;
  }
  if (args[1] != "pull") throw slamperf::UsageError("unknown sysroot action '" + args[1] + "' (expected: pull)");
  po::options_description opts("slamperf sysroot pull");
  std::string host, out, identity, remote_root;
  opts.add_options()("help,h", "this help")
      ("host", po::value(&host)->required(), "the board: user@host[:port] (your ssh config applies)")
      ("output,o", po::value(&out)->required(), "folder to create or update")
      ("identity", po::value(&identity), "ssh private key (default: agent / ssh config)")
      ("remote-root", po::value(&remote_root)->default_value("/"), "the board's root on the remote machine");
  slamperf::cli::Args rest(args.begin() + 1, args.end());
  auto argv = slamperf::cli::to_argv(rest);
  po::variables_map vm;
  po::store(po::command_line_parser(static_cast<int>(rest.size()), argv.data()).options(opts).run(), vm);
  if (vm.count("help")) {
    std::cout << opts << "\n";
    return 0;
  }
  po::notify(vm);
  auto board = slamperf::deploy::parse_remote_target(host, identity);
  auto r = slamperf::deploy::pull_sysroot(board, out, remote_root);
  std::printf("sysroot of %s in %s (%d absolute symlinks made relative)%s\n", board.display().c_str(), out.c_str(),
              r.symlinks_rewritten, r.partial ? "; some root-only files were not readable" : "");
  std::printf("use it with: cmake --preset aarch64 -DSLAMPERF_SYSROOT=%s   (or --preset armhf)\n", out.c_str());
  return 0;
}

}  // namespace

SLAMPERF_COMMAND("sysroot", "copy a board's libraries and headers for cross builds (sysroot pull)", run_sysroot);
