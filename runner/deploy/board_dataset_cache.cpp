#include "runner/deploy/board_dataset_cache.h"

#include <unistd.h>

#include <nlohmann/json.hpp>

#include <cstdio>

#include "runner/common/error.h"
#include "runner/deploy/remote_shell.h"
#include "runner/deploy/stamped_memo.h"
#include "runner/run/file_hash.h"
#include "runner/run/run_session.h"

namespace fs = std::filesystem;

namespace slamperf::deploy {

std::string dataset_content_hash(const fs::path& local) {
  if (fs::is_directory(local)) return "dir-" + run::directory_content_key(local);
  const fs::path abs = fs::absolute(local).lexically_normal();
  const fs::path cache = run::user_cache_dir();
  StampedMemo memo(cache.empty() ? fs::path{} : cache / "remote-hashes.json", true);
  const std::string hash =
      memo.get(abs.string(), abs, [&] { return nlohmann::json(run::sha256_file(abs)); }).get<std::string>();
  memo.save();
  return hash;
}

CachedDataset ensure_on_board(const RemoteTarget& board, const std::string& dest, const fs::path& local) {
  if (!fs::exists(local)) throw UserError("input '" + local.string() + "' does not exist");
  CachedDataset c;
  c.hash = dataset_content_hash(local);
  // The name inside the hash's folder is fixed (extension kept: the runner may go by it), so two
  // local copies of one dataset under different names share one board copy.
  const fs::path abs = fs::absolute(local).lexically_normal();
  const std::string name = fs::is_directory(abs) ? "dataset" : "dataset" + abs.extension().string();
  const std::string dir = dest + "/cache/datasets/" + c.hash.substr(0, 32);
  c.remote_path = dir + "/" + name;
  auto exists = run_remote(board, "test -e " + shell_quote(c.remote_path));
  if (exists.exit_code == 0) return c;

  const std::string partial = dir + ".partial-" + std::to_string(getpid());  // concurrent runs copy apart
  auto mk = run_remote(board, "mkdir -p " + shell_quote(partial));
  if (mk.exit_code != 0) throw UserError("cannot create " + partial + " on " + board.display() + ": " + last_line(mk.err));
  // rsync SRC/ DIR/dataset/ for a folder, SRC DIR/dataset.ext for a file: either way the copy gets the fixed name.
  const std::string source = fs::is_directory(abs) ? abs.string() + "/" : abs.string();
  std::fprintf(stderr, "slamperf remote: copying %s to the board's dataset cache\n", local.string().c_str());
  run_rsync(board, {"-a", "--partial", source, board.login() + ":" + partial + "/" + name + (fs::is_directory(abs) ? "/" : "")},
            "copying dataset '" + local.string() + "' to " + board.display());
  // Another run may have completed the same copy meanwhile; a folder without the file (an
  // earlier layout, a damaged cache) is replaced.
  auto mv = run_remote(board, "if [ -e " + shell_quote(c.remote_path) + " ]; then rm -rf " + shell_quote(partial) +
                                  "; else rm -rf " + shell_quote(dir) + " && mv " + shell_quote(partial) + " " +
                                  shell_quote(dir) + "; fi");
  if (mv.exit_code != 0) throw UserError("cannot complete the dataset copy on " + board.display() + ": " + last_line(mv.err));
  c.copied = true;
  return c;
}

}  // namespace slamperf::deploy
