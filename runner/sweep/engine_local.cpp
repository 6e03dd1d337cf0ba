// --engine local: one thread per board, each running its board's jobs one after the other,
// every job a child `slamperf sweep --exec-job` like the other engines start.
#include <map>
#include <thread>

#include "runner/sweep/child_process.h"
#include "runner/sweep/job_engine.h"

namespace slamperf::sweep {

void run_local(const JobBatch& batch, const std::vector<size_t>& pending) {
  std::map<std::string, std::vector<size_t>> by_board;
  for (size_t i : pending) by_board[batch.jobs[i].board].push_back(i);
  const std::string exe = self_exe().string(), file = batch_file(batch).string();
  std::vector<std::thread> boards;
  for (const auto& [board, jobs] : by_board)
    boards.emplace_back([&, jobs = jobs] {
      for (size_t i : jobs) {
        run_child({exe, "sweep", "--exec-job", file, "--job", std::to_string(i)});
      }
    });
  for (auto& t : boards) t.join();
}

}  // namespace slamperf::sweep
