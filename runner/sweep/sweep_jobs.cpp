#include "runner/sweep/sweep_jobs.h"

#include "boards/profile/board_profile.h"
#include "runner/common/error.h"
#include "runner/deploy/remote_shell.h"
#include "runner/run/plugin_library.h"
#include "runner/run/plugin_search.h"
#include "runner/run/run_plan.h"

namespace fs = std::filesystem;

namespace slamperf::sweep {
namespace {

std::string at(const fs::path& file, int line) { return file.string() + ":" + std::to_string(line) + ": "; }

void check_remote_board(const fs::path& file, const PlanBoard& board) {
  deploy::RemoteTarget target = deploy::parse_remote_target(board.host, board.identity);
  const std::string where = at(file, board.line) + "board " + board.name + ": ";
  deploy::ProcessResult r;
  try {
    r = deploy::run_remote(target, "cat " + deploy::shell_quote(board.dest + "/BUNDLE.json"));
  } catch (const UserError& e) {
    throw UsageError(where + "no host serves it: " + e.what());
  }
  if (r.exit_code != 0)
    throw UsageError(where + "no slamperf bundle in " + board.dest + " on " + target.display() +
                     " (slamperf deploy --board " + board.profile + " --host " + board.host + " --dest " + board.dest + ")");
  std::string deployed;
  try {
    deployed = nlohmann::json::parse(r.out).value("board", "");
  } catch (const std::exception&) {
    throw UsageError(where + board.dest + "/BUNDLE.json on " + target.display() + " is damaged; deploy again");
  }
  if (deployed != board.profile)
    throw UsageError(where + "the bundle on " + target.display() + " was deployed for " +
                     (deployed.empty() ? std::string("no board") : deployed) + ", not " + board.profile +
                     " (a job for one profile never runs on another)");
}

}  // namespace

fs::path engine_dir(const fs::path& out) { return out / ".sweep"; }

void check_boards(const SweepPlan& plan) {
  for (const PlanAlgorithm& algo : plan.algorithms) {
    // The plugin's own declarations judge each parameter, as `run` would on every board.
    try {
      auto library = run::PluginLibrary::load(run::find_plugin(algo.plugin));
      auto declared = run::probe_parameters(*library);
      for (const auto& [name, value] : algo.params) declared.set(name, value, "params." + name);
    } catch (const UserError& e) {
      throw UsageError(at(plan.file, algo.line) + "algorithm " + algo.alias + ": " + e.what());
    }
  }
  check_board_list(plan.file, plan.boards);
}

void check_board_list(const fs::path& file, const std::vector<PlanBoard>& boards) {
  for (const PlanBoard& board : boards) {
    try {
      boards::find_profile(board.profile);
    } catch (const UserError& e) {
      throw UsageError(at(file, board.line) + "board " + board.name + ": " + e.what());
    }
    if (!board.local()) check_remote_board(file, board);
  }
}

std::vector<std::string> board_job_argv(const PlanBoard& board, const std::vector<std::string>& run) {
  if (board.local()) return run;
  std::vector<std::string> argv{"remote", "--host", board.host, "--dest", board.dest};
  if (!board.identity.empty()) argv.insert(argv.end(), {"--identity", board.identity});
  argv.push_back("--");
  argv.insert(argv.end(), run.begin(), run.end());
  return argv;
}

JobBatch expand_jobs(const SweepPlan& plan, const fs::path& out) {
  JobBatch batch;
  batch.work_dir = fs::absolute(engine_dir(out)).lexically_normal();
  for (const PlanBoard& board : plan.boards) batch.boards.push_back(board.name);
  for (const PlanBoard& board : plan.boards)
    for (const PlanDataset& ds : plan.datasets)
      for (const PlanAlgorithm& algo : plan.algorithms)
        for (int rep = 1; rep <= plan.repeats; ++rep) {
          const std::string id = board.name + "/" + ds.name + "/" + algo.alias + "/" + std::to_string(rep);
          Job job{id, board.name, {}, out / board.name / ds.name / algo.alias / std::to_string(rep)};
          std::vector<std::string> run{"run", "-i", fs::absolute(ds.path).lexically_normal().string(), "-a",
                                       algo.plugin + "=" + algo.alias};
          for (const auto& [name, value] : algo.params) run.insert(run.end(), {"-p", algo.alias + "." + name + "=" + value});
          run.insert(run.end(), {"--board", board.profile});
          run.insert(run.end(), plan.run_options.begin(), plan.run_options.end());
          run.insert(run.end(), {"-o", fs::absolute(job.result_dir).lexically_normal().string()});
          job.argv = board_job_argv(board, run);
          batch.jobs.push_back(std::move(job));
        }
  return batch;
}

nlohmann::json sweep_record(const SweepPlan& plan, const JobBatch& batch, EngineKind engine) {
  nlohmann::json j = {{"schema_version", 1}, {"plan", fs::absolute(plan.file).string()}, {"engine", to_string(engine)},
                      {"repeats", plan.repeats}, {"run_options", plan.run_options}};
  for (const PlanBoard& b : plan.boards) j["boards"].push_back({{"name", b.name}, {"profile", b.profile}, {"host", b.host}});
  size_t n = 0;
  for (const PlanBoard& board : plan.boards)
    for (const PlanDataset& ds : plan.datasets)
      for (const PlanAlgorithm& algo : plan.algorithms)
        for (int rep = 1; rep <= plan.repeats; ++rep) {
          nlohmann::json params = nlohmann::json::object();
          for (const auto& [name, value] : algo.params) params[name] = value;
          j["jobs"].push_back({{"id", batch.jobs[n].id}, {"board", board.name}, {"profile", board.profile},
                               {"dataset", ds.name}, {"alias", algo.alias}, {"plugin", algo.plugin},
                               {"params", params}, {"repeat", rep}, {"result_dir", batch.jobs[n].id}});
          ++n;
        }
  return j;
}

}  // namespace slamperf::sweep
