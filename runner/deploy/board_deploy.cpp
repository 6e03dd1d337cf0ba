#include "runner/deploy/board_deploy.h"

#include <algorithm>
#include <cstdio>

#include "runner/common/error.h"
#include "runner/deploy/elf_info.h"
#include "runner/deploy/remote_shell.h"

namespace slamperf::deploy {
namespace {

std::string first_line(const std::string& s) { return s.substr(0, s.find('\n')); }

std::string remote_path(const RemoteTarget& board, const std::string& path) { return board.login() + ":" + path; }

}  // namespace

BoardFacts board_facts(const RemoteTarget& board) {
  ProcessResult r = run_remote(board, "uname -m && uname -r");
  if (r.exit_code != 0) throw UserError("cannot query " + board.display() + " (uname failed: " + last_line(r.err) + ")");
  const auto lines = split_lines(r.out);
  BoardFacts f;
  f.machine = lines.empty() ? "" : lines[0];
  f.kernel = lines.size() < 2 ? "" : lines[1];
  return f;
}

DeployResult deploy_bundle(const RemoteTarget& board, const Bundle& bundle, const std::string& dest) {
  DeployResult result;
  result.facts = board_facts(board);
  require_remote_program(board, "rsync", "to copy the bundle");
  const std::string qdest = shell_quote(dest);
  auto mk = run_remote(board, "mkdir -p " + qdest + "/lib");
  if (mk.exit_code != 0)
    throw UserError("cannot create " + dest + " on " + board.display() + ": " + last_line(mk.err));

  // The loader alone first (small): if the board cannot start it, nothing else is copied.
  const std::string dest_slash = dest.empty() || dest.back() == '/' ? dest : dest + "/";
  run_rsync(board, {"-a", (bundle.dir / "lib" / bundle.loader).string(), remote_path(board, dest_slash + "lib/")},
            "copying the bundle's loader to " + board.display());
  auto probe = run_remote(board, "cd " + qdest + " && ${SLAMPERF_BOARD_EMULATOR:-} ./lib/" + shell_quote(bundle.loader) +
                                     " --version || exit 99");  // not 255, which means ssh failed
  if (probe.exit_code != 0)
    throw UserError("the board " + board.display() + " (" + result.facts.machine + ") cannot run the " +
                    bundle.architecture + " bundle (" + last_line(probe.err + probe.out) +
                    "); deploy a build of its architecture (--board / --build-dir)");
  result.emulated = !machine_runs(result.facts.machine, bundle.architecture);

  const std::vector<std::string> sync{"-a", "--delete", "--exclude=/BUNDLE.json", "--filter=P /cache/",
                                      "--filter=P /results/", bundle.dir.string() + "/", remote_path(board, dest_slash)};
  // The same bundle already there, unmodified: leave it alone (a run on the board keeps going).
  auto board_info = run_remote(board, "cat " + qdest + "/BUNDLE.json");
  if (board_info.exit_code == 0 && board_info.out.find(bundle.hash) != std::string::npos) {
    std::vector<std::string> dry = sync;
    dry.insert(dry.begin(), {"--dry-run", "--itemize-changes"});
    const std::string changes = run_rsync(board, dry, "comparing the bundle on " + board.display());
    // Only folder times differ (".d..t......"): assembling touches them; nothing to copy.
    const auto lines = split_lines(changes);
    result.up_to_date = std::all_of(lines.begin(), lines.end(), [](const std::string& l) { return l.rfind(".d", 0) == 0; });
  }
  if (!result.up_to_date) {
    run_remote(board, "rm -f " + qdest + "/BUNDLE.json");  // incomplete until the copy has finished
    run_rsync(board, sync, "copying the bundle to " + board.display() + ":" + dest);
    run_rsync(board, {"-a", (bundle.dir / "BUNDLE.json").string(), remote_path(board, dest_slash)},
              "copying BUNDLE.json to " + board.display());
  }

  auto version = run_remote(board, "cd " + qdest + " && ./bin/slamperf version");
  if (version.exit_code != 0)
    throw UserError("the bundle was copied to " + board.display() + ":" + dest + " but does not start there (" +
                    last_line(version.err + version.out) + ")");
  result.version_line = first_line(version.out);
  return result;
}

}  // namespace slamperf::deploy
