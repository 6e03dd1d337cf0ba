// `slamperf sweep PLAN.yaml [--engine local|parallel|slurm] [--resume] -o DIR`: every board x
// dataset x algorithm x repeat of the plan as one `slamperf run`, on its board, one at a time
// per board, through an established engine (docs/sweep.md).
#include <boost/program_options.hpp>

#include <cstdio>
#include <fstream>

#include "runner/cli/command_registry.h"
#include "runner/common/error.h"
#include "runner/common/output_dir.h"
#include "runner/sweep/job_engine.h"
#include "runner/sweep/sweep_jobs.h"
#include "runner/sweep/sweep_plan.h"

namespace fs = std::filesystem;
namespace po = boost::program_options;

namespace {

using slamperf::UsageError;
using namespace slamperf::sweep;

nlohmann::json read_json(const fs::path& file) {
  std::ifstream in(file);
  try {
    return nlohmann::json::parse(in);
  } catch (const std::exception&) {
    throw slamperf::UserError(file.string() + " is damaged");
  }
}

// --resume continues the sweep that the folder holds, with the same jobs.
void check_resumable(const fs::path& out, const nlohmann::json& record) {
  const fs::path file = out / "sweep.json";
  if (!fs::exists(file))
    throw UsageError("--resume: " + out.string() + " holds no sweep (no sweep.json); start it without --resume");
  const nlohmann::json old = read_json(file);
  std::vector<std::string> before, now;
  for (const auto& j : old.value("jobs", nlohmann::json::array())) before.push_back(j.value("id", ""));
  for (const auto& j : record["jobs"]) now.push_back(j["id"]);
  if (before != now)
    throw UsageError("--resume: the plan's jobs differ from those of the sweep in " + out.string() +
                     " (same datasets, algorithms, boards and repeats needed; or start a new -o)");
}

int run_sweep(slamperf::cli::Invocation& command) {
  std::string plan_file, engine_name, out_text, exec_batch;
  size_t exec_index = 0;
  command.usage("PLAN.yaml [--engine local|parallel|slurm] [--resume] -o DIR");
  command.add_options()
      ("engine", po::value(&engine_name)->default_value("local"), "local (this process), parallel (GNU parallel) or slurm")
      ("resume", po::bool_switch(), "continue the interrupted sweep in -o: finished jobs are kept, the others run")
      ("output,o", po::value(&out_text), "the sweep folder: DIR/<board>/<dataset>/<alias>/<repeat>/")
      ("overwrite", po::bool_switch(), "replace a folder that holds an earlier sweep")
      ("exec-job", po::value(&exec_batch), "(used by the engines) run one job of this batch file")
      ("job", po::value(&exec_index), "(with --exec-job) the job's index");
  command.positional("plan", po::value(&plan_file), "the plan (YAML: datasets, algorithms, boards, repeats, run_options)");
  if (!command.parse()) return 0;
  const auto& vm = command.vm();
  if (!exec_batch.empty()) {
    if (!vm.count("job")) throw UsageError("--exec-job needs --job N");
    return exec_job(exec_batch, exec_index);
  }
  if (plan_file.empty()) throw UsageError("no plan: slamperf sweep PLAN.yaml -o DIR");
  if (out_text.empty()) throw UsageError("-o DIR is required (the sweep folder)");
  const EngineKind engine = parse_engine(engine_name);
  const bool resume = vm["resume"].as<bool>();
  const fs::path out(out_text);

  // Everything that can be wrong is checked before the first job runs.
  const SweepPlan plan = parse_plan(plan_file);
  if (resume && vm["overwrite"].as<bool>()) throw UsageError("--resume and --overwrite exclude each other");
  const JobBatch batch = expand_jobs(plan, out);
  const nlohmann::json record = sweep_record(plan, batch, engine);
  std::vector<fs::path> inputs{plan.file};
  for (const PlanDataset& d : plan.datasets) inputs.push_back(d.path);
  if (resume) {
    check_resumable(out, record);
  } else {
    try {
      slamperf::check_output_dir(out, vm["overwrite"].as<bool>(),
                                 slamperf::output_kind_marked_by("slamperf sweep", {"sweep.json"}), inputs);
    } catch (const UsageError& e) {
      if (!fs::exists(out / "sweep.json")) throw;
      throw UsageError(std::string(e.what()) + ", or --resume to continue the sweep in it");
    }
  }
  check_engine(engine, batch.boards);
  check_boards(plan);
  if (!resume) slamperf::replace_output_dir(out);

  fs::create_directories(out);
  {
    std::ofstream f(out / "sweep.json");
    f << record.dump(1) << "\n";
    if (!f) throw slamperf::UserError("cannot write " + (out / "sweep.json").string());
  }
  std::fprintf(stderr, "slamperf sweep: %zu jobs on %zu boards (engine %s)\n", batch.jobs.size(), batch.boards.size(),
               to_string(engine));
  const int left = run_batch(engine, batch);
  size_t failed = 0;
  for (const Job& job : batch.jobs) {
    if (!job_finished(job.result_dir)) continue;
    std::ifstream in(job.result_dir / "summary.json");
    failed += nlohmann::json::parse(in).value("status", "") == "failed" ? 1 : 0;
  }
  std::fprintf(stderr, "slamperf sweep: %zu finished (%zu with a failed run), %d unfinished; results in %s\n",
               batch.jobs.size() - static_cast<size_t>(left), failed, left, out.string().c_str());
  if (left > 0) {
    std::fprintf(stderr, "slamperf sweep: re-run with --resume to run the unfinished jobs (logs in %s)\n",
                 (engine_dir(out) / "logs").string().c_str());
    return 1;
  }
  return failed > 0 ? 3 : 0;
}

}  // namespace

SLAMPERF_COMMAND("sweep", "run a plan of benchmarks (datasets x algorithms x boards x repeats) with local, GNU parallel or Slurm",
                 run_sweep);
