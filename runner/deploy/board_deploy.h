// `slamperf deploy`: copies an assembled bundle to a board over rsync (only what changed),
// after checking that the board can run its architecture, and proves it runs there.
#pragma once
#include <string>

#include "runner/deploy/bundle_assembler.h"
#include "runner/deploy/remote_target.h"

namespace slamperf::deploy {

struct BoardFacts {
  std::string machine;  // uname -m
  std::string kernel;   // uname -r
};

// uname -m / -r of the board; throws UserError for ssh failures (unreachable, key, host key).
BoardFacts board_facts(const RemoteTarget& board);

struct DeployResult {
  BoardFacts facts;
  std::string version_line;  // first line of `bin/slamperf version` run on the board
  bool emulated = false;     // the board's kernel is another architecture (binfmt / emulator)
  bool up_to_date = false;   // the board had exactly this bundle: nothing was copied
};

// dest: folder on the board, relative to the login's home unless absolute. Its cache/ and
// results/ subfolders (slamperf remote) are kept. BUNDLE.json is written last, so an
// interrupted copy (full disk, lost link) leaves a bundle that `slamperf remote` refuses.
DeployResult deploy_bundle(const RemoteTarget& board, const Bundle& bundle, const std::string& dest);

}  // namespace slamperf::deploy
