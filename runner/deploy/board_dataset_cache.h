// Datasets on the board, kept in <dest>/cache/datasets/<content hash>/dataset[.ext] so a dataset is
// copied once per content, whatever its local name or path. A copy goes to <hash>.partial and
// is renamed when complete, so an interrupted copy is never used.
#pragma once
#include <filesystem>
#include <string>

#include "runner/deploy/remote_target.h"

namespace slamperf::deploy {

// SHA-256 of a file, or the content key of a dataset directory (names, sizes, mtimes). File
// hashes are remembered in the user's cache (~/.cache/slamperf/remote-hashes.json) by path,
// size and modification time, so a large dataset is hashed once.
std::string dataset_content_hash(const std::filesystem::path& local);

struct CachedDataset {
  std::string remote_path;   // relative to the login's home unless dest is absolute
  std::string hash;
  bool copied = false;       // false: it was already in the cache
};

CachedDataset ensure_on_board(const RemoteTarget& board, const std::string& dest, const std::filesystem::path& local);

}  // namespace slamperf::deploy
