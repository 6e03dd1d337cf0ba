// `slamperf explore`: design-space exploration of one algorithm's parameters on one dataset,
// each trial an ordinary `slamperf run`; the Pareto front of the chosen objectives. docs/explore.md.
#include <boost/program_options.hpp>

#include <algorithm>
#include <cstdio>
#include <set>

#include "runner/cli/command_registry.h"
#include "runner/common/error.h"
#include "runner/common/printable.h"
#include "runner/dataset/container.h"
#include "runner/explore/campaign.h"
#include "runner/explore/engine_executor.h"
#include "runner/run/plugin_library.h"
#include "runner/run/plugin_search.h"
#include "runner/run/run_plan.h"
#include "runner/run/run_session.h"
#include "runner/sweep/job_engine.h"
#include "runner/sweep/sweep_plan.h"

namespace po = boost::program_options;
namespace fs = std::filesystem;

namespace {

using namespace slamperf;

explore::Measurable measurable(const std::string& input, const fs::path& dir,
                               const std::vector<std::string>& run_options) {
  explore::Measurable m;
  nlohmann::json provenance;
  const fs::path container_path = run::resolve_input(input, dir, provenance);
  auto container = dataset::Container::open(container_path);
  m.ground_truth = container.find_sensor(dataset::SensorType::GtTrajectory) != nullptr;
  m.gt_cloud = container.find_sensor(dataset::SensorType::GtPointCloud) != nullptr;
  m.power = std::find(run_options.begin(), run_options.end(), "--power") != run_options.end();
  return m;
}

int run_explore(cli::Invocation& command) {
  // The words after "--" are the trials' run options, not explore's: explore's own words are
  // parsed on their own, so that a stray word before "--" is refused like anywhere else.
  const cli::Args& args = command.args();
  const auto separator = std::find(args.begin(), args.end(), "--");
  std::vector<std::string> run_options;
  if (separator != args.end()) run_options.assign(separator + 1, args.end());
  cli::Invocation own(command.path(), cli::Args(args.begin(), separator));
  own.usage(
      "-i DATA -a ALGO[=alias] [-p alias.param=v ...] [--space NAME=LO:HI[:int|:log] | NAME=a|b|c ...] "
      "--objectives fps,ate[,energy,rer,heap] [--constraint 'ate<=0.05'] --budget N [--seed S] "
      "[--optimizer nsga2|tpe|random] [--engine local|parallel|slurm [--boards FILE]] [--jobs N] -o DIR "
      "[-- run options]");
  own.about("Re-run with the same -o DIR to resume.");
  std::string input, algorithm, objectives_arg, optimizer = "tpe", engine_name = "local", boards_file, output;
  std::vector<std::string> params, space, constraints;
  int64_t budget = 0, jobs = 1;
  uint64_t seed = 1;
  own.add_options()
      ("input,i", po::value(&input)->value_name("file|dir"), "dataset (as for slamperf run)")
      ("algorithm,a", po::value(&algorithm)->value_name("name[=alias]"), "the plugin to explore")
      ("param,p", po::value(&params)->composing()->value_name("alias.name=value"), "a parameter fixed in every trial")
      ("space", po::value(&space)->composing()->value_name("NAME=LO:HI[:int|:log] | NAME=a|b|c"),
       "a parameter to explore and its range or choices (default: every declared range or choice list)")
      ("objectives", po::value(&objectives_arg)->value_name("fps,ate,..."),
       "what to optimise: fps (maximised), ate (m), energy (J/frame), rer (m), heap (bytes)")
      ("constraint", po::value(&constraints)->composing()->value_name("NAME<=V"),
       "a trial breaking it is infeasible, e.g. 'ate<=0.05'")
      ("budget", po::value(&budget)->value_name("N"), "number of trials, the defaults (trial 0) included")
      ("seed", po::value(&seed)->value_name("S"), "optimiser seed (default 1)")
      ("optimizer", po::value(&optimizer)->value_name("name"), "tpe (Optuna, default), nsga2 (pagmo2) or random")
      ("engine", po::value(&engine_name)->value_name("name"),
       "where trials run: local (default), parallel (GNU parallel) or slurm, over the --boards")
      ("boards", po::value(&boards_file)->value_name("FILE"),
       "with --engine parallel|slurm: the boards (a YAML 'boards:' list as in a sweep plan), one trial per board at a time")
      ("jobs", po::value(&jobs)->value_name("N"),
       "trials run at once (local: default 1, timings share the CPU; parallel|slurm: default one per board)")
      ("output,o", po::value(&output)->value_name("DIR"), "campaign folder (a new or empty one, or this campaign's to resume)");
  if (!own.parse()) return 0;
  const auto& vm = own.vm();

  if (input.empty()) throw UsageError("no input given (-i DATA)");
  if (algorithm.empty()) throw UsageError("no algorithm given (-a ALGO)");
  if (output.empty()) throw UsageError("no campaign folder given (-o DIR)");
  if (objectives_arg.empty()) throw UsageError("no objectives given (--objectives fps,ate)");
  if (!vm.count("budget")) throw UsageError("no budget given (--budget N)");
  if (budget < 1) throw UsageError("--budget must be at least 1 (got " + std::to_string(budget) + ")");
  if (jobs < 1) throw UsageError("--jobs must be at least 1 (got " + std::to_string(jobs) + ")");
  if (optimizer != "nsga2" && optimizer != "tpe" && optimizer != "random")
    throw UsageError("--optimizer: '" + optimizer + "' is not available (valid: nsga2, tpe, random)");
  const sweep::EngineKind engine = sweep::parse_engine(engine_name);
  std::vector<sweep::PlanBoard> boards;
  if (engine == sweep::EngineKind::local) {
    if (!boards_file.empty()) throw UsageError("--boards needs --engine parallel or slurm (local runs on this machine)");
  } else {
    if (boards_file.empty())
      throw UsageError("--engine " + engine_name + " needs --boards FILE (a YAML 'boards:' list, as in a sweep plan)");
    if (std::any_of(run_options.begin(), run_options.end(),
                    [](const std::string& w) { return w == "--board" || w.rfind("--board=", 0) == 0; }))
      throw UsageError("run option --board: with --boards each trial's board profile comes from the boards file");
    boards = sweep::parse_boards_file(boards_file);
    if (!vm.count("jobs")) jobs = static_cast<int64_t>(boards.size());
  }

  explore::CampaignSpec spec;
  spec.dir = output;
  spec.objectives = explore::parse_objectives(objectives_arg);
  for (const auto& c : constraints) spec.constraints.push_back(explore::parse_constraint(c));
  const auto m = measurable(input, spec.dir, run_options);
  for (const auto& o : spec.objectives) explore::require_measurable(o.name, o.metric, m, "--objectives");
  for (const auto& c : spec.constraints) explore::require_measurable(c.name, c.metric, m, "--constraint " + c.text);

  const auto request = run::parse_algorithm_arg(algorithm);
  auto library = run::PluginLibrary::load(run::find_plugin(request.plugin));
  auto declared = run::probe_parameters(*library);
  spec.alias = request.alias.empty() ? library->name() : request.alias;
  std::vector<std::string> fixed;
  for (const auto& p : params) {
    const auto r = run::parse_param_arg(p);
    if (r.alias != spec.alias) throw UsageError("-p " + p + ": no algorithm '" + r.alias + "' (it is " + spec.alias + ")");
    declared.set(r.name, r.value, "-p " + p);
    fixed.push_back(r.name);
  }
  spec.space = explore::SearchSpace::build(declared, space, fixed);
  for (const auto& p : spec.space.params()) spec.defaults[p.name] = declared.find(p.name)->decl.default_value;

  spec.slamperf = fs::read_symlink("/proc/self/exe");
  spec.input = fs::absolute(input).lexically_normal().string();
  spec.algorithm = algorithm;
  spec.fixed_params = params;
  spec.run_options = run_options;
  spec.space_specs = space;
  spec.budget = budget;
  spec.seed = seed;
  spec.optimizer = optimizer;
  spec.batch = static_cast<size_t>(jobs);
  explore::check_campaign_dir(spec);
  auto executor = engine == sweep::EngineKind::local
                      ? explore::make_local_executor(static_cast<int>(jobs))
                      : explore::make_engine_executor(engine, boards_file, boards, spec.dir);
  return explore::run_campaign(spec, *executor);
}

}  // namespace

SLAMPERF_COMMAND("explore", "search an algorithm's parameters for the Pareto front of speed, accuracy, energy",
                 run_explore);
