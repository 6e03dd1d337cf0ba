#include "runner/deploy/remote_run.h"

#include <signal.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include <cstdio>
#include <fstream>

#include "runner/common/error.h"
#include "runner/common/output_dir.h"
#include "runner/deploy/board_dataset_cache.h"
#include "runner/deploy/board_deploy.h"
#include "runner/deploy/remote_run_args.h"
#include "runner/deploy/remote_shell.h"
#include "runner/run/json_file.h"
#include "runner/run/run_interrupt.h"
#include "runner/run/run_session.h"

namespace fs = std::filesystem;

namespace slamperf::deploy {
namespace {

// "20261213T120000Z-4242": the UTC time in ISO 8601's basic format, and our pid.
std::string run_id() {
  std::string t = run::utc_now_iso8601();
  std::erase_if(t, [](char c) { return c == '-' || c == ':'; });
  return t + "-" + std::to_string(getpid());
}

nlohmann::json read_bundle_info(const RemoteTarget& board, const std::string& dest) {
  auto r = run_remote(board, "cat " + shell_quote(dest + "/BUNDLE.json"));
  if (r.exit_code != 0)
    throw UserError("no complete slamperf bundle in " + dest + " on " + board.display() +
                    " (run `slamperf deploy --board <name> --host " + board.display() + "` first)");
  try {
    return nlohmann::json::parse(r.out);
  } catch (const std::exception&) {
    throw UserError(board.display() + ":" + dest + "/BUNDLE.json is damaged; deploy again");
  }
}

// CPU frequency policies and their governors, as the board has them before the run.
nlohmann::json board_governors(const RemoteTarget& board) {
  auto r = run_remote(board,
                      "for p in /sys/devices/system/cpu/cpufreq/policy*; do "
                      "[ -r \"$p/scaling_governor\" ] && echo \"${p##*/} $(cat \"$p/scaling_governor\") "
                      "$(cat \"$p/related_cpus\" 2>/dev/null)\"; done; true");
  nlohmann::json g = nlohmann::json::object();
  for (const std::string& line : split_lines(r.out)) {
    const size_t a = line.find(' ');
    if (a == std::string::npos) continue;
    const size_t b = line.find(' ', a + 1);
    g[line.substr(0, a)] = {{"governor", line.substr(a + 1, b == std::string::npos ? std::string::npos : b - a - 1)},
                            {"cpus", b == std::string::npos ? "" : line.substr(b + 1)}};
  }
  return g;
}

}  // namespace

int remote_run(const RemoteRunRequest& request) {
  const RemoteTarget& board = request.board;
  const std::string& dest = request.dest;
  if (request.command.empty()) throw UsageError("no command for the board (slamperf remote --host H -- run ...)");
  const bool is_run = request.command.front() == "run";
  RunArgs args{request.command, {}, std::nullopt};
  bool replacing = false;
  if (is_run) {
    args = split_run_args(request.command);
    for (size_t slot : args.input_slots)  // local mistakes first, before any connection
      if (!fs::exists(args.args[slot])) throw UserError("input '" + args.args[slot] + "' does not exist");
    std::vector<fs::path> inputs;
    for (size_t slot : args.input_slots) inputs.emplace_back(args.args[slot]);
    replacing = check_output_dir(args.output.value_or("slamperf-results"), args.overwrite, run::run_output_kind(), inputs);
  }
  const nlohmann::json bundle = read_bundle_info(board, dest);
  const BoardFacts facts = board_facts(board);
  nlohmann::json datasets = nlohmann::json::array();
  if (is_run) {
    for (size_t slot : args.input_slots) {
      const std::string local = args.args[slot];
      CachedDataset c = ensure_on_board(board, dest, local);
      datasets.push_back({{"local", local}, {"board", c.remote_path}, {"hash", c.hash}, {"copied", c.copied}});
      // relative to dest: the remote command runs there
      args.args[slot] = c.remote_path.rfind(dest + "/", 0) == 0 ? c.remote_path.substr(dest.size() + 1) : c.remote_path;
    }
  }
  const std::string id = run_id();
  const std::string remote_out = "results/" + id;
  const std::string pidfile = "results/" + id + ".pid";
  std::vector<std::string> words{"./bin/slamperf"};
  words.insert(words.end(), args.args.begin(), args.args.end());
  if (is_run) {
    words.insert(words.end(), {"-o", remote_out});
    if (request.progress) words.push_back("--progress");
  }
  const nlohmann::json governors = board_governors(board);
  const std::string command = "cd " + shell_quote(dest) + " && mkdir -p results && SLAMPERF_PIDFILE=" +
                              shell_quote(pidfile) + " " + shell_join(words) +
                              "; exit $?";  // the shell waits: a runner killed by a signal exits 128+N, not ssh's 255

  int code = 0;
  {
    run::InterruptGuard interrupt_guard;
    int handled = 0;
    code = run_process_streamed(ssh_argv(board, command), [&](pid_t ssh_pid) {
      const int requests = run::interrupt_count();
      if (requests == handled) return;
      if (handled == 0) {
        std::fprintf(stderr, "\nslamperf remote: stopping the run on %s (Ctrl-C again to stop waiting)\n",
                     board.display().c_str());
        run_process(ssh_argv(board, "cd " + shell_quote(dest) + " && [ -f " + shell_quote(pidfile) + " ] && kill -INT \"$(cat " +
                                        shell_quote(pidfile) + ")\""));
      }
      if (requests >= 2) kill(ssh_pid, SIGTERM);
      handled = requests;
    });
  }
  run_process(ssh_argv(board, "cd " + shell_quote(dest) + " && rm -f " + shell_quote(pidfile)));
  if (!is_run) return code == 255 ? 1 : code;

  const fs::path local_out = args.output.value_or("slamperf-results");
  // A run that failed at start-up (an unknown plugin, a bad option) made no result folder on
  // the board: its own error is all there is to say. Only ssh failing (255) leaves it unknown.
  const int board_has_results =
      run_process(ssh_argv(board, "cd " + shell_quote(dest) + " && test -d " + shell_quote(remote_out))).exit_code;
  if (board_has_results == 1) return code == 255 ? 1 : code;
  if (replacing)
    std::fprintf(stderr, "slamperf remote: replacing the earlier results in %s (--overwrite)\n", local_out.string().c_str());
  replace_output_dir(local_out);
  bool pulled = true;
  try {
    run_rsync(board, {"-a", board.login() + ":" + dest + "/" + remote_out + "/", local_out.string() + "/"},
              "pulling the results from " + board.display());
  } catch (const UserError& e) {
    pulled = false;
    std::fprintf(stderr, "slamperf remote: %s\n", e.what());
  }
  const fs::path manifest_path = local_out / "manifest.json";
  if (pulled && fs::exists(manifest_path)) {
    nlohmann::json manifest;
    {
      std::ifstream in(manifest_path);
      manifest = nlohmann::json::parse(in, nullptr, false);
    }
    if (!manifest.is_discarded()) {
      manifest["remote"] = {{"host", board.display()},
                            {"board", bundle.value("board", "")},
                            {"machine", facts.machine},
                            {"kernel", facts.kernel},
                            {"governors", governors},
                            {"bundle_hash", bundle.value("bundle_hash", "")},
                            {"bundle_architecture", bundle.value("architecture", "")},
                            {"bundle_glibc", bundle.value("glibc", "")},
                            {"board_results", dest + "/" + remote_out},
                            {"datasets", datasets},
                            {"exit_status", code}};
      run::write_json_atomic(manifest_path, manifest);
    }
  }
  if (code == 255) {
    std::fprintf(stderr, "slamperf remote: the connection to %s failed during the run; %s\n", board.display().c_str(),
                 pulled ? ("what was measured is in " + local_out.string()).c_str() : "nothing could be pulled");
    return 1;
  }
  if (!pulled) return code == 0 ? 1 : code;
  if (code > 128 && code != 130 && code != 143 && code != 129)
    std::fprintf(stderr, "slamperf remote: the run on %s was killed by signal %d; what was measured is in %s\n",
                 board.display().c_str(), code - 128, local_out.string().c_str());
  else if (code >= 129)
    std::fprintf(stderr, "slamperf remote: stopped; what was measured is in %s\n", local_out.string().c_str());
  else
    std::fprintf(stderr, "slamperf remote: results of %s in %s (also kept on the board in %s/%s)\n",
                 board.display().c_str(), local_out.string().c_str(), dest.c_str(), remote_out.c_str());
  return code;
}

}  // namespace slamperf::deploy
