// `slamperf remote --host user@board [--dest DIR] -- run -i DATASET -a ALGO ...`: runs a slamperf
// command with the bundle on the board; for `run`, datasets are copied on demand into the
// board's cache and the results are pulled into -o (docs/deploy.md).
#include <unistd.h>

#include <boost/program_options.hpp>
#include <algorithm>
#include <cstdio>

#include "cli/command_registry.h"
#include "common/error.h"
#include "deploy/remote_run.h"
#include "deploy/remote_shell.h"

namespace po = boost::program_options;

namespace {

int run_remote_command(const slamperf::cli::Args& args) {
  auto sep = std::find(args.begin(), args.end(), "--");
  slamperf::cli::Args own(args.begin(), sep);
  po::options_description opts("slamperf remote [options] -- <command> [args]   (e.g. -- run -i room.spseq -a kfusion-cpp -o out)");
  std::string host, identity, dest;
  opts.add_options()("help,h", "this help")
      ("host", po::value(&host)->required(), "the board: user@host[:port] (your ssh config, agent and ProxyJump apply)")
      ("identity", po::value(&identity), "ssh private key (default: agent / ssh config)")
      ("dest", po::value(&dest)->default_value("slamperf"), "the bundle's folder on the board (slamperf deploy --dest)");
  po::variables_map vm;
  if (!slamperf::cli::parse_options(own, opts, {}, vm)) return 0;
  if (sep == args.end() || sep + 1 == args.end())
    throw slamperf::UsageError("no command for the board: slamperf remote --host H -- run -i DATASET -a ALGO");
  slamperf::deploy::RemoteRunRequest request;
  request.board = slamperf::deploy::parse_remote_target(host, identity);
  request.dest = dest;
  request.command.assign(sep + 1, args.end());
  request.progress = isatty(STDERR_FILENO);
  slamperf::deploy::SharedConnection connection(request.board);
  return slamperf::deploy::remote_run(request);
}

}  // namespace

SLAMPERF_COMMAND("remote", "run a benchmark on a board over ssh and pull its results (after slamperf deploy)", run_remote_command);
