// `slamperf remote --host user@board -- run -i DATASET -a ALGO ...`: runs a benchmark with the
// bundle deployed on the board (slamperf deploy), copying datasets on demand into the board's
// cache, streaming the run's progress, and pulling the result folder back into a local one
// whose manifest.json gains a "remote" block (board, kernel, governors, bundle hash).
// Ctrl-C (SIGINT/SIGTERM) stops the run on the board and still pulls what was measured. The
// local folder follows run's rule (common/output_dir.h), checked before anything happens on the
// board; a board run that made no result folder (it failed at start-up) pulls nothing.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "runner/deploy/remote_target.h"

namespace slamperf::deploy {

struct RemoteRunRequest {
  RemoteTarget board;
  std::string dest = "slamperf";            // the bundle's folder on the board
  std::vector<std::string> command;         // "run", ... (or any other slamperf command)
  bool progress = false;                    // ask the board's runner for its progress line
};

// Returns the remote command's exit status (run: 0, 3, 128+signal); 1 when the connection
// failed during the run (after pulling what could be pulled).
int remote_run(const RemoteRunRequest& request);

}  // namespace slamperf::deploy
