#include "runner/explore/campaign.h"

#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>

#include "runner/common/checked_file.h"
#include "runner/common/error.h"
#include "runner/common/output_dir.h"
#include "runner/common/printable.h"
#include "runner/explore/optimizer.h"
#include "runner/explore/pareto_front.h"
#include "runner/explore/trials_table.h"

namespace fs = std::filesystem;

namespace slamperf::explore {
namespace {

std::string trial_name(int64_t trial) {
  char text[24];
  std::snprintf(text, sizeof text, "%04lld", static_cast<long long>(trial));
  return text;
}

std::string first_difference(const nlohmann::json& was, const nlohmann::json& now) {
  for (auto it = now.begin(); it != now.end(); ++it)
    if (!was.contains(it.key()) || was[it.key()] != it.value())
      return it.key() + " was " + (was.contains(it.key()) ? was[it.key()].dump() : "absent") + ", now " + it.value().dump();
  return "explore.json differs";
}

class Campaign {
 public:
  Campaign(const CampaignSpec& spec, TrialExecutor& executor)
      : spec_(spec), executor_(executor), table_(spec.dir / "trials.csv", objective_columns(), param_names()) {}

  void run() {
    const size_t recorded = table_.rows().size();
    if (recorded) std::printf("explore: resuming %s: %zu trial(s) recorded\n", printable(spec_.dir.string()).c_str(), recorded);
    OptimizerSetup setup;
    setup.dimensions = spec_.space.dimensions();
    setup.x0 = spec_.space.encode(spec_.defaults);
    setup.seed = spec_.seed;
    setup.batch = spec_.batch;
    std::vector<Fitness> f0;
    const bool more = evaluate({setup.x0}, f0);
    setup.f0 = f0.at(0);
    if (more) {
      const EvaluateBatch evaluate_fn = [this](const std::vector<std::vector<double>>& xs, std::vector<Fitness>& fs) {
        return evaluate(xs, fs);
      };
      if (spec_.optimizer == "nsga2") run_nsga2(setup, evaluate_fn);
      else if (spec_.optimizer == "tpe") run_tpe(setup, evaluate_fn);
      else run_random_search(setup, evaluate_fn);
    }
    write_front(spec_.dir, table_, spec_.objectives, param_names());
    size_t feasible = 0;
    for (const auto& [id, row] : table_.rows()) feasible += row.ok ? 1 : 0;
    std::printf("explore: %zu trial(s), %zu feasible; front in %s\n", table_.rows().size(), feasible,
                printable((spec_.dir / "front.json").string()).c_str());
  }

 private:
  std::vector<std::string> objective_columns() const {
    std::vector<std::string> out;
    for (const auto& o : spec_.objectives) out.push_back(o.name);
    return out;
  }
  std::vector<std::string> param_names() const {
    std::vector<std::string> out;
    for (const auto& p : spec_.space.params()) out.push_back(p.name);
    return out;
  }

  Fitness fitness_of(const TrialRow& row) const {
    if (!row.ok) return Fitness(spec_.objectives.size(), kInfeasiblePenalty);
    return oriented(row, spec_.objectives);
  }

  TrialJob job_for(int64_t trial, const ParamValues& values) const {
    TrialJob job;
    job.trial = trial;
    job.run_dir = spec_.dir / "trials" / trial_name(trial);
    job.log = spec_.dir / "trials" / (trial_name(trial) + ".log");
    job.argv = {spec_.slamperf.string(), "run", "-i", spec_.input, "-a", spec_.algorithm};
    for (const auto& p : spec_.fixed_params) job.argv.insert(job.argv.end(), {"-p", p});
    if (trial != 0)  // trial 0 runs with the plugin's own defaults, nothing passed
      for (const auto& [name, value] : values) job.argv.insert(job.argv.end(), {"-p", spec_.alias + "." + name + "=" + value});
    job.argv.insert(job.argv.end(), spec_.run_options.begin(), spec_.run_options.end());
    job.argv.insert(job.argv.end(), {"-o", job.run_dir.string()});
    return job;
  }

  void record(int64_t trial, const ParamValues& values, int exit_code) {
    const fs::path run_dir = spec_.dir / "trials" / trial_name(trial);
    // Not the trial's result but explore's problem: the run could not start (127), or refused
    // the run options after -- (2). Stop without recording it; a re-run tries it again.
    if ((exit_code == 127 || exit_code == 2) && !fs::exists(run_dir / "summary.json")) {
      const std::string last = last_log_line(spec_.dir / "trials" / (trial_name(trial) + ".log"));
      const std::string why = "trial " + std::to_string(trial) + ": " + (last.empty() ? "slamperf run failed" : last);
      if (exit_code == 2) throw UsageError(why);
      throw UserError(why);
    }
    auto score = score_run(run_dir, exit_code, spec_.dir / "trials" / (trial_name(trial) + ".log"), spec_.objectives,
                           spec_.constraints);
    TrialRow row;
    row.trial = trial;
    row.ok = score.feasible;
    row.reason = score.reason;
    row.values = score.values;
    for (const auto& name : param_names()) row.params.push_back(values.at(name));
    row.run_dir = "trials/" + trial_name(trial);
    table_.append(row);
    std::string line = "trial " + trial_name(trial) + " " + (row.ok ? "ok" : "infeasible");
    for (size_t k = 0; k < spec_.objectives.size(); ++k)
      if (row.values[k]) line += " " + spec_.objectives[k].name + " " + format_value(*row.values[k]);
    if (!row.ok) line += " (" + row.reason + ")";
    std::printf("%s\n", printable(line).c_str());
    std::fflush(stdout);
  }

  bool evaluate(const std::vector<std::vector<double>>& xs, std::vector<Fitness>& fs) {
    std::vector<TrialJob> jobs;
    std::map<int64_t, ParamValues> proposed;
    std::vector<int64_t> ids;
    for (const auto& x : xs) {
      if (next_trial_ >= spec_.budget) break;
      const int64_t trial = next_trial_++;
      ids.push_back(trial);
      const ParamValues values = trial == 0 ? spec_.defaults : spec_.space.decode(x);
      proposed[trial] = values;
      if (const TrialRow* row = table_.find(trial)) {
        const auto names = param_names();
        for (size_t i = 0; i < names.size(); ++i)
          if (row->params[i] != values.at(names[i]))
            throw UserError(printable((spec_.dir / "trials.csv").string()) + ": trial " + std::to_string(trial) +
                            " ran with " + names[i] + "=" + row->params[i] + " but the optimiser now proposes " +
                            values.at(names[i]) + " (was trials.csv edited, or the plugin changed?)");
        continue;
      }
      const fs::path run_dir = spec_.dir / "trials" / trial_name(trial);
      if (run_finished(run_dir)) {
        record(trial, values, -1);  // finished before a kill, but not yet recorded
        continue;
      }
      std::error_code ec;
      fs::remove_all(run_dir, ec);  // a run cut short by a kill: run again from scratch
      if (ec) throw UserError("cannot remove '" + printable(run_dir.string()) + "': " + ec.message());
      jobs.push_back(job_for(trial, values));
    }
    if (!jobs.empty()) {
      fs::create_directories(spec_.dir / "trials");
      executor_.run(jobs, [&](const TrialDone& done) { record(done.trial, proposed.at(done.trial), done.exit_code); });
      write_front(spec_.dir, table_, spec_.objectives, param_names());
    }
    for (int64_t trial : ids) fs.push_back(fitness_of(*table_.find(trial)));
    return next_trial_ < spec_.budget;
  }

  const CampaignSpec& spec_;
  TrialExecutor& executor_;
  TrialsTable table_;
  int64_t next_trial_ = 0;
};

}  // namespace

nlohmann::json CampaignSpec::identity() const {
  nlohmann::json objective_names = nlohmann::json::array(), constraint_texts = nlohmann::json::array();
  for (const auto& o : objectives) objective_names.push_back(o.name);
  for (const auto& c : constraints) constraint_texts.push_back(c.text);
  return {{"input", input},           {"algorithm", algorithm},     {"params", fixed_params},
          {"space", space_specs},     {"objectives", objective_names}, {"constraints", constraint_texts},
          {"seed", seed},             {"optimizer", optimizer},     {"run_options", run_options}};
}

bool is_explore_dir(const fs::path& dir) { return fs::is_regular_file(dir / "explore.json"); }

bool check_campaign_dir(const CampaignSpec& spec) {
  const std::string where = "-o " + printable(spec.dir.string());
  if (is_explore_dir(spec.dir)) {
    std::ifstream in(spec.dir / "explore.json");
    std::stringstream text;
    text << in.rdbuf();
    auto j = nlohmann::json::parse(text.str(), nullptr, false);
    if (j.is_discarded() || !j.contains("campaign"))
      throw UsageError(where + ": explore.json is not a campaign file slamperf explore wrote");
    if (j["campaign"] != spec.identity())
      throw UsageError(where + " holds a campaign started with another command (" +
                       first_difference(j["campaign"], spec.identity()) +
                       "); re-run it with its own options to resume, or pick another -o");
    return true;
  }
  check_output_dir(spec.dir, false, output_kind_marked_by("slamperf explore", {"explore.json"}));
  return false;
}

int run_campaign(const CampaignSpec& spec, TrialExecutor& executor) {
  if (!is_explore_dir(spec.dir)) {
    std::error_code ec;
    fs::create_directories(spec.dir, ec);
    if (ec) throw UserError("cannot create '" + printable(spec.dir.string()) + "': " + ec.message());
    nlohmann::json j = {{"schema_version", 1}, {"made_by", "slamperf explore"}, {"campaign", spec.identity()}};
    write_file_atomic(spec.dir / "explore.json", j.dump(2) + "\n");
  }
  Campaign(spec, executor).run();
  return 0;
}

}  // namespace slamperf::explore
