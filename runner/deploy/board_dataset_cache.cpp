#include "deploy/board_dataset_cache.h"

#include <unistd.h>

#include <nlohmann/json.hpp>

#include <cstdio>
#include <cstdlib>
#include <fstream>

#include "common/error.h"
#include "deploy/remote_shell.h"
#include "run/file_hash.h"
#include "run/json_file.h"
#include "run/run_session.h"

namespace fs = std::filesystem;

namespace slamperf::deploy {
namespace {

fs::path hash_memo_file() {
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg) return fs::path(xdg) / "slamperf/remote-hashes.json";
  if (const char* home = std::getenv("HOME"); home && *home) return fs::path(home) / ".cache/slamperf/remote-hashes.json";
  return {};
}

}  // namespace

std::string dataset_content_hash(const fs::path& local) {
  if (fs::is_directory(local)) return "dir-" + run::directory_content_key(local);
  const fs::path abs = fs::absolute(local).lexically_normal();
  const auto size = fs::file_size(abs);
  const auto mtime = fs::last_write_time(abs).time_since_epoch().count();
  const fs::path memo_path = hash_memo_file();
  nlohmann::json memo = nlohmann::json::object();
  if (!memo_path.empty() && fs::exists(memo_path)) {
    try {
      std::ifstream in(memo_path);
      memo = nlohmann::json::parse(in);
    } catch (const std::exception&) {
      memo = nlohmann::json::object();  // a damaged memo is only a lost shortcut
    }
  }
  const std::string key = abs.string();
  if (memo.contains(key) && memo[key].value("size", uint64_t{0}) == size &&
      memo[key].value("mtime", int64_t{0}) == static_cast<int64_t>(mtime))
    return memo[key]["sha256"].get<std::string>();
  const std::string hash = run::sha256_file(abs);
  if (!memo_path.empty()) {
    memo[key] = {{"size", size}, {"mtime", static_cast<int64_t>(mtime)}, {"sha256", hash}};
    std::error_code ec;
    fs::create_directories(memo_path.parent_path(), ec);
    try {
      run::write_json_atomic(memo_path, memo);
    } catch (const std::exception&) {
    }
  }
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
