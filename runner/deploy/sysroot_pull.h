// `slamperf sysroot pull`: copies a board's /lib, /usr/lib and /usr/include into a local folder
// usable as -DSLAMPERF_SYSROOT (rsync, only what changed), then makes its absolute symlinks
// relative so they resolve inside the copy rather than on the build machine.
#pragma once
#include <filesystem>

#include "runner/deploy/remote_target.h"

namespace slamperf::deploy {

struct SysrootPullResult {
  int symlinks_rewritten = 0;
  bool partial = false;  // some files on the board were unreadable (rsync exit 23/24)
};

// remote_root: where the board's root is on the remote machine ("/" for a real board; a rootfs
// folder for an emulated board or an L4T Linux_for_Tegra/rootfs on a flashing host).
SysrootPullResult pull_sysroot(const RemoteTarget& board, const std::filesystem::path& out_dir,
                               const std::string& remote_root = "/");

// Rewrites every absolute symlink under root into the relative link that points at the same
// path inside root. Returns how many links changed.
int make_symlinks_relative(const std::filesystem::path& root);

}  // namespace slamperf::deploy
