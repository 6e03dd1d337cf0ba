#include "runner/deploy/sysroot_pull.h"

#include <system_error>

#include "runner/common/error.h"
#include "runner/deploy/process.h"
#include "runner/deploy/remote_shell.h"

namespace fs = std::filesystem;

namespace slamperf::deploy {

int make_symlinks_relative(const fs::path& root) {
  int changed = 0;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(root, fs::directory_options::skip_permission_denied, ec);
       it != fs::recursive_directory_iterator(); it.increment(ec)) {
    if (ec) break;
    if (!it->is_symlink(ec)) continue;
    const fs::path link = it->path();
    const fs::path target = fs::read_symlink(link, ec);
    if (ec || !target.is_absolute()) continue;
    const fs::path inside = root / target.relative_path();
    const fs::path relative = inside.lexically_relative(link.parent_path());
    fs::remove(link, ec);
    fs::create_symlink(relative, link, ec);
    if (ec) throw UserError("cannot rewrite symlink " + link.string() + ": " + ec.message());
    ++changed;
  }
  return changed;
}

SysrootPullResult pull_sysroot(const RemoteTarget& board, const fs::path& out_dir, const std::string& remote_root) {
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (ec) throw UserError("cannot create output folder " + out_dir.string() + ": " + ec.message());
  require_remote_program(board, "rsync", "to copy the board's libraries");
  SysrootPullResult result;
  if (remote_root.empty() || remote_root.front() != '/')
    throw UsageError("--remote-root '" + remote_root + "' must be an absolute path");
  std::string root = remote_root;
  while (root.size() > 1 && root.back() == '/') root.pop_back();
  // "ROOT/./lib": rsync --relative recreates only the part after "/./".
  const std::string src = board.login() + ":" + (root == "/" ? std::string() : root) + "/.";
  // --relative keeps /lib, /usr/lib, /usr/include at the same place under out_dir; -a keeps
  // symlinks as links (fixed below); --delete makes a re-pull an exact mirror.
  std::vector<std::string> args{"-a", "--relative", "--delete", "--info=stats0",
                                src + "/lib", src + "/usr/lib", src + "/usr/include", out_dir.string() + "/"};
  try {
    run_rsync(board, args, "copying the sysroot of " + board.display());
  } catch (const UserError& e) {
    // Exit 23/24: some files vanished or were unreadable (root-only files): still usable.
    const std::string msg = e.what();
    if (msg.find("rsync exit 23") == std::string::npos && msg.find("rsync exit 24") == std::string::npos) throw;
    result.partial = true;
  }
  result.symlinks_rewritten = make_symlinks_relative(out_dir);
  return result;
}

}  // namespace slamperf::deploy
