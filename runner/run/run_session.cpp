#include "runner/run/run_session.h"

#include <csignal>
#include <cstdio>

#include "runner/common/build_info.h"
#include "runner/common/error.h"
#include "runner/common/output_dir.h"
#include "runner/dataset/container.h"
#include "runner/run/algorithm_supervisor.h"
#include "runner/run/file_hash.h"
#include "runner/run/heap_counters.h"
#include "runner/run/host_info.h"
#include "runner/run/json_file.h"
#include "runner/run/preload_budget.h"
#include "runner/run/results_writer.h"
#include "runner/run/run_accuracy.h"
#include "runner/run/run_interrupt.h"
#include "runner/run/run_plan.h"
#include "runner/run/run_reconstruction.h"
#include "runner/summary/summary_table.h"

namespace fs = std::filesystem;

namespace slamperf::run {
namespace {

nlohmann::json dataset_json(const dataset::Container& c, const nlohmann::json& provenance) {
  nlohmann::json sensors = nlohmann::json::array();
  for (const auto& s : c.sensors()) {
    nlohmann::json j = {{"id", s.id}, {"name", s.name}, {"type", dataset::to_string(s.type)}, {"rate_hz", s.rate_hz}};
    if (s.camera.width) {
      j["width"] = s.camera.width;
      j["height"] = s.camera.height;
    }
    j["frames"] = c.frames_of(s.id).size();
    sensors.push_back(j);
  }
  nlohmann::json metadata = nlohmann::json::object();
  for (const auto& [k, v] : c.metadata()) metadata[k] = v;
  nlohmann::json j = {{"path", fs::absolute(c.path()).string()},
                      {"sha256", sha256_file(c.path())},
                      {"size_bytes", c.file_size()},
                      {"format_version", c.format_version()},
                      {"frames", c.frame_count()},
                      {"sensors", sensors},
                      {"metadata", metadata}};
  j.update(provenance);
  return j;
}

nlohmann::json build_json() {
  const auto& info = build_info();
  nlohmann::json features = nlohmann::json::object();
  for (const auto& [name, on] : info.features) features[name] = on;
  features["heap_tracking"] = heap::tracking_available();
  return {{"version", info.version}, {"git_hash", info.git_hash}, {"target_arch", info.target_arch},
          {"features", features}};
}

nlohmann::json harness_total(const nlohmann::json& algorithms) {
  double loop = 0, outside_us_frames = 0;
  int64_t frames = 0;
  nlohmann::json allocs = nullptr;
  for (const auto& a : algorithms) {
    if (!a.contains("harness") || !a["harness"].contains("loop_wall_s")) continue;
    const auto& h = a["harness"];
    int64_t n = a["frames"]["processed"].get<int64_t>();
    loop += h["loop_wall_s"].get<double>();
    outside_us_frames += h["outside_plugin_us_per_frame"].get<double>() * static_cast<double>(n);
    frames += n;
    if (!h["runner_allocations_steady_state"].is_null())
      allocs = (allocs.is_null() ? 0 : allocs.get<uint64_t>()) + h["runner_allocations_steady_state"].get<uint64_t>();
  }
  return {{"loop_wall_s", loop},
          {"outside_plugin_us_per_frame", frames ? outside_us_frames / static_cast<double>(frames) : 0.0},
          {"runner_allocations_steady_state", allocs}};
}

}  // namespace

OutputDirKind run_output_kind() {
  OutputDirKind kind = output_kind_marked_by("slamperf run", {"manifest.json", "summary.json"});
  kind.option = "-o";
  return kind;
}

namespace {

// The last word on summary.json. When even that cannot be written, says so on stderr, since
// the file on disk then still holds an earlier state (e.g. "running").
bool write_summary_or_say_so(const fs::path& path, const nlohmann::json& summary) {
  try {
    write_json_atomic(path, summary);
    return true;
  } catch (const UserError& e) {
    std::fprintf(stderr, "slamperf run: error: %s; it does not hold the outcome of this run (\"%s\")\n", e.what(),
                 summary.value("status", "").c_str());
    return false;
  }
}

}  // namespace

int execute_run(const RunRequest& request, std::vector<std::unique_ptr<Measurement>> measurements) {
  heap::Scope runner(true);
  InterruptGuard interrupt_guard;
  // Past a file-size limit (ulimit -f) a write fails with EFBIG, which the result files report
  // like a full disk, instead of the default SIGXFSZ killing the runner mid-row.
  std::signal(SIGXFSZ, SIG_IGN);
  // Refused before any work; replaced only once the plan is valid, so a run that fails at
  // start-up leaves an earlier result folder as it was.
  const bool replacing = check_output_dir(request.output_dir, request.overwrite, run_output_kind(), {request.input});
  nlohmann::json provenance = {{"source_directory", nullptr}};
  fs::path input = resolve_input(request.input, request.output_dir, provenance);
  dataset::Container container = dataset::Container::open(input);
  RunPlan plan = make_plan(container, request.algorithms, request.params, request.sensors, request.start,
                           request.frames);
  if (request.loop.preload)
    for (const auto& spec : plan.algorithms) check_preload_fits(container, spec.schedule, spec.alias);
  // Read (and checked: a NaN pose is refused naming its frame) before anything is written.
  const Trajectory ground_truth = ground_truth_trajectory(container);

  // Without a user cache, a converted dataset lives in <outdir>/cache (input_resolution.cpp).
  const std::vector<std::string> keep = user_cache_dir().empty() ? std::vector<std::string>{"cache"}
                                                                 : std::vector<std::string>{};
  if (replacing) std::fprintf(stderr, "slamperf run: replacing the earlier results in %s (--overwrite)\n",
                              request.output_dir.string().c_str());
  replace_output_dir(request.output_dir, keep);

  nlohmann::json manifest;
  manifest["schema_version"] = kManifestSchemaVersion;
  manifest["hash"] = "sha256";
  manifest["started_utc"] = utc_now_iso8601();
  manifest["finished_utc"] = nullptr;
  manifest["command_line"] = request.command_line;
  manifest["slamperf"] = build_json();
  manifest["options"] = request.options_json;
  manifest["dataset"] = dataset_json(container, provenance);
  manifest["algorithms"] = nlohmann::json::array();
  for (const auto& spec : plan.algorithms) {
    const auto& d = spec.library->descriptor();
    manifest["algorithms"].push_back(
        {{"alias", spec.alias},
         {"plugin", spec.library->name()},
         {"plugin_version", d.version ? d.version : ""},
         {"path", spec.library->path().string()},
         {"sha256", sha256_file(spec.library->path())},
         {"abi", std::to_string(d.abi.major) + "." + std::to_string(d.abi.minor)},
         {"sensor_set", sensor_set_names(spec.sensors.set)},
         {"sensors", sensor_names(spec.sensors)},
         {"parameters", spec.params.values_json()}});
  }
  manifest["host"] = host_info();
  manifest["measurements"] = nlohmann::json::object();
  const fs::path manifest_path = request.output_dir / "manifest.json";
  const fs::path summary_path = request.output_dir / "summary.json";
  write_json_atomic(manifest_path, manifest);

  nlohmann::json summary;
  summary["schema_version"] = kSummarySchemaVersion;
  summary["status"] = "running";
  summary["error"] = nullptr;
  summary["dataset"] = {{"path", manifest["dataset"]["path"]}, {"frames", container.frame_count()}};
  summary["algorithms"] = nlohmann::json::array();
  write_json_atomic(summary_path, summary);

  // From here on summary.json says "running": whatever stops the run must leave it "failed",
  // with the reason.
  try {
    std::vector<Measurement*> active;
    for (auto& m : measurements) active.push_back(m.get());
    RunInfo info{request.output_dir, {}};
    for (const auto& spec : plan.algorithms) info.aliases.push_back(spec.alias);
    for (auto* m : active) m->begin_run(info);

    // Every measurement column is known now, so frames.csv is written once, row by row.
    std::vector<std::string> measurement_columns;
    for (auto* m : active)
      for (auto& c : m->frame_columns()) measurement_columns.push_back(std::move(c));
    ResultsWriter writer(request.output_dir, std::move(measurement_columns), request.log_frames, request.progress);
    bool all_ok = true;
    for (size_t i = 0; i < plan.algorithms.size(); ++i) {
      const AlgorithmSpec& spec = plan.algorithms[i];
      AlgorithmResult result;
      if (!spec.skipped.empty()) {
        result.status = "skipped";
        result.error = spec.skipped;
      } else if (!writer.error().empty()) {
        result.status = "failed";
        result.error = "not started: the results could not be written";
      } else if (interrupt_signal() == 0) {
        result = run_isolated(spec, container, request.loop, active, request.output_dir, writer);
        if (!writer.error().empty()) {
          result.status = "failed";
          result.error = writer.error() + " (the result files hold its first " +
                         std::to_string(writer.frames_written()) + " frames)";
        }
      } else {
        result.status = "interrupted";
        result.error = "not started: the run was stopped before it";
      }
      nlohmann::json block = summary_block(spec, result);
      add_accuracy(ground_truth, result.trajectory, spec.sensors.monocular, block);
      add_reconstruction(container, request.output_dir, spec.alias, block);
      block["harness"] = result.harness;
      for (auto* m : active) m->end_algorithm(spec.alias, result.intervals, block);
      manifest["algorithms"][i]["measurements"] = result.reports;
      all_ok = all_ok && result.status == "ok";
      if (result.status != "ok" && !request.log_frames)
        std::fprintf(stderr, "slamperf run: %s: %s: %s\n", spec.alias.c_str(), result.status.c_str(),
                     result.error.value_or("").c_str());
      summary["algorithms"].push_back(block);
      if (!writer.error().empty()) summary["error"] = writer.error();
      if (writer.error().empty()) write_json_atomic(summary_path, summary);
    }
    const bool write_fault = !writer.error().empty();
    if (!write_fault)
      for (auto* m : active) m->end_run(summary, manifest);
    summary["harness"] = harness_total(summary["algorithms"]);
    const int stop_signal = interrupt_signal();
    if (write_fault) summary["error"] = writer.error();
    summary["status"] = write_fault ? "failed" : stop_signal != 0 ? "interrupted" : all_ok ? "ok" : "failed";
    bool complete = write_summary_or_say_so(summary_path, summary);
    manifest["finished_utc"] = utc_now_iso8601();
    try {
      write_json_atomic(manifest_path, manifest);
    } catch (const UserError& e) {
      std::fprintf(stderr, "slamperf run: error: %s; its finished_utc stays null\n", e.what());
      complete = false;
    }
    // The compact per-algorithm table, on the terminal channel (stderr, like the progress bar),
    // so stdout stays the machine-readable --log-frames table.
    summary::TableStyle style;
    style.color = summary::supports_color(stderr);
    std::fputs(summary::render_table(summary, style).c_str(), stderr);
    if (write_fault || !complete) {
      std::fprintf(stderr, "slamperf run: error: the results in %s are incomplete: %s\n",
                   request.output_dir.string().c_str(),
                   write_fault ? writer.error().c_str() : "see above");
      return 1;
    }
    if (stop_signal != 0) {
      std::fprintf(stderr, "slamperf run: stopped by %s; results of the frames measured are in %s\n",
                   signal_name(stop_signal).c_str(), request.output_dir.string().c_str());
      return 128 + stop_signal;
    }
    return all_ok ? 0 : 3;
  } catch (const std::exception& e) {
    summary["status"] = "failed";
    if (!summary["error"].is_string()) summary["error"] = e.what();
    write_summary_or_say_so(summary_path, summary);
    throw;
  }
}

}  // namespace slamperf::run
