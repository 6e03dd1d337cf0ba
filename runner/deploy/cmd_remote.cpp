// `slamperf remote --host user@board [--dest DIR] -- run -i DATASET -a ALGO ...`: runs a slamperf
// command with the bundle on the board; for `run`, datasets are copied on demand into the
// board's cache and the results are pulled into -o (docs/deploy.md).
#include <unistd.h>

#include <boost/program_options.hpp>
#include <algorithm>
#include <cstdio>

#include "runner/cli/command_registry.h"
#include "runner/common/error.h"
#include "runner/deploy/remote_run.h"
#include "runner/deploy/remote_run_args.h"
#include "runner/deploy/remote_shell.h"
#include "runner/run/run_options.h"

namespace po = boost::program_options;

namespace {

// The board's `run` is read here first, by run's own declarations and checks, so that it
// accepts and refuses the same words as a local run, before any dataset is copied; what the
// board gets is those words with the inputs and output spelled in full, for their rewriting.
// Returns false when it asked for --help (printed here).
bool check_forwarded_run(std::vector<std::string>& words) {
  slamperf::run::RunOptions values;
  slamperf::cli::Invocation run("run", words);
  run.usage(slamperf::run::kRunUsage);
  slamperf::run::declare_run_options(run.options(), values);
  if (!run.parse()) return false;
  slamperf::run::check_run_options(values, run.vm());
  words = slamperf::deploy::canonical_run_words(run.parsed_options());
  return true;
}

int run_remote_command(slamperf::cli::Invocation& command) {
  const auto& args = command.args();
  auto sep = std::find(args.begin(), args.end(), "--");
  command.usage("--host user@board [options] -- <command> [args]   (e.g. -- run -i room.spseq -a kfusion-cpp -o out)");
  std::string host, identity, dest;
  std::vector<std::string> board_command;
  command.add_options()
      ("host", po::value(&host)->required(), "the board: user@host[:port] (your ssh config, agent and ProxyJump apply)")
      ("identity", po::value(&identity), "ssh private key (default: agent / ssh config)")
      ("dest", po::value(&dest)->default_value("slamperf"), "the bundle's folder on the board (slamperf deploy --dest)");
  // Everything after "--" is the board's command line, not remote's options.
  command.positional("command", po::value(&board_command), "the slamperf command to run on the board, after --", -1);
  if (!command.parse()) return 0;
  if (sep == args.end() || sep + 1 == args.end())
    throw slamperf::UsageError("no command for the board: slamperf remote --host H -- run -i DATASET -a ALGO");
  slamperf::deploy::RemoteRunRequest request;
  request.board = slamperf::deploy::parse_remote_target(host, identity);
  request.dest = dest;
  request.command.assign(sep + 1, args.end());
  if (request.command.front() == "run" && !check_forwarded_run(request.command)) return 0;
  request.progress = isatty(STDERR_FILENO);
  slamperf::deploy::SharedConnection connection(request.board);
  return slamperf::deploy::remote_run(request);
}

}  // namespace

SLAMPERF_COMMAND("remote", "run a benchmark on a board over ssh and pull its results (after slamperf deploy)", run_remote_command);
