#include "runner/summary/summary_table.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "runner/common/printable.h"

namespace slamperf::summary {
namespace {

// A number at a JSON path, NaN when absent or not a number.
double at(const nlohmann::json& j, std::initializer_list<const char*> path) {
  const nlohmann::json* cur = &j;
  for (const char* key : path) {
    if (!cur->is_object() || !cur->contains(key)) return NAN;
    cur = &(*cur)[key];
  }
  return cur->is_number() ? cur->get<double>() : NAN;
}

// Fixed-point with `decimals`, or `decimals` significant digits when `significant`.
std::string fmt(double v, int decimals, double scale = 1.0, bool significant = false) {
  if (!std::isfinite(v)) return "-";
  char buf[64];
  if (significant)
    std::snprintf(buf, sizeof buf, "%.*g", decimals, v * scale);
  else
    std::snprintf(buf, sizeof buf, "%.*f", decimals, v * scale);
  return buf;
}

// Escaped for the terminal: names and messages may carry a dataset's control bytes.
std::string text(const nlohmann::json& j, const char* key, const char* fallback = "-") {
  return j.contains(key) && j[key].is_string() ? printable(j[key].get<std::string>()) : fallback;
}

// The messages of an algorithm's "warnings" entries.
std::vector<std::string> warnings_of(const nlohmann::json& a) {
  std::vector<std::string> out;
  if (!a.contains("warnings") || !a["warnings"].is_array()) return out;
  for (const auto& w : a["warnings"])
    if (w.is_object()) out.push_back(text(w, "message", "(no message)"));
  return out;
}

// When the scope total is missing because some rails stopped answering (a total is never
// half-counted), the rails that were measured: "A15 0.0123 J/frame, A7 0.004 J/frame; not
// measured: GPU". Empty when the total exists or no rail was measured.
std::string partial_rails(const nlohmann::json& energy) {
  if (std::isfinite(at(energy, {"scope_total", "J_per_frame_median"})) || !energy.contains("rails") ||
      !energy["rails"].is_object())
    return {};
  std::string measured, missing;
  for (const auto& [rail, stats] : energy["rails"].items()) {
    const double j = at(stats, {"J_per_frame_median"});
    if (std::isfinite(j))
      measured += (measured.empty() ? "" : ", ") + rail + " " + fmt(j, 4, 1, true) + " J/frame";
    else
      missing += (missing.empty() ? "" : ", ") + rail;
  }
  if (measured.empty()) return {};
  return measured + (missing.empty() ? "" : "; not measured: " + missing);
}

// "sensors: orb cam0 (grey), vo cam0+cam1 (grey+stereo)": what each algorithm was given.
// Empty when no algorithm records its sensors (a skipped one, or a summary that predates them).
std::string sensors_line(const nlohmann::json& algorithms) {
  std::string out;
  for (const auto& a : algorithms) {
    if (!a.contains("sensors") || !a["sensors"].is_array() || a["sensors"].empty()) continue;
    std::string names, set;
    for (const auto& n : a["sensors"])
      if (n.is_string()) names += (names.empty() ? "" : "+") + printable(n.get<std::string>());
    if (a.contains("sensor_set") && a["sensor_set"].is_array())
      for (const auto& n : a["sensor_set"])
        if (n.is_string()) set += (set.empty() ? "" : "+") + n.get<std::string>();
    out += (out.empty() ? "sensors: " : ", ") + text(a, "alias") + " " + names + (set.empty() ? "" : " (" + set + ")");
  }
  return out.empty() ? out : out + "\n";
}

}  // namespace

bool supports_color(std::FILE* stream) {
  if (std::getenv("NO_COLOR")) return false;
  const char* term = std::getenv("TERM");
  return isatty(fileno(stream)) && term && std::strcmp(term, "dumb") != 0;
}

std::string render_table(const nlohmann::json& summary, const TableStyle& style) {
  const std::vector<std::string> header = {
      "algorithm", "status", "ok/lost", "fps", "p95 ms", "ATE cm", "RPE cm",
      "heap MB", "RSS MB", "GPU MB", "J/frame", "W mean", "dyn J"};
  std::vector<std::vector<std::string>> rows;
  std::vector<bool> failed;
  std::vector<std::vector<std::string>> warnings;
  bool any_energy = false;
  const double mb = 1.0 / (1024.0 * 1024.0);
  if (summary.contains("algorithms") && summary["algorithms"].is_array()) {
    for (const auto& a : summary["algorithms"]) {
      const auto& energy = a.contains("energy") ? a["energy"] : nlohmann::json::object();
      const double median = at(a, {"frame_time_s", "median"});
      const double ok = at(a, {"frames", "ok"}), lost = at(a, {"frames", "lost"});
      std::string ok_lost = fmt(ok, 0) + "/" + fmt(lost, 0);
      double j_frame = at(energy, {"scope_total", "J_per_frame_median"});
      any_energy = any_energy || std::isfinite(j_frame) || !partial_rails(energy).empty();
      const std::string status = text(a, "status", "unknown");
      warnings.push_back(warnings_of(a));
      // A completed run with a warning is marked, not shown as a plain "ok".
      rows.push_back({text(a, "alias"), status == "ok" && !warnings.back().empty() ? "warning" : status, ok_lost,
                      fmt(median > 0 ? 1.0 / median : NAN, 1),
                      fmt(at(a, {"frame_time_s", "p95"}), 2, 1e3),
                      fmt(at(a, {"ate", "rmse"}), 2, 100),
                      fmt(at(a, {"rpe", "trans", "rmse"}), 3, 100),
                      fmt(at(a, {"memory", "heap_peak_bytes"}), 1, mb),
                      fmt(at(a, {"memory", "rss_peak_bytes"}), 1, mb),
                      fmt(at(a, {"memory", "gpu_peak_bytes"}), 1, mb),
                      fmt(j_frame, 4, 1, true), fmt(at(energy, {"scope_total", "W_mean"}), 3, 1, true),
                      fmt(at(energy, {"dynamic_J"}), 4, 1, true)});
      failed.push_back(status != "ok");
    }
  }
  // Energy columns only when something measured energy.
  const size_t ncols = any_energy ? header.size() : header.size() - 3;
  std::vector<size_t> width(ncols);
  for (size_t c = 0; c < ncols; ++c) {
    width[c] = header[c].size();
    for (const auto& r : rows) width[c] = std::max(width[c], r[c].size());
  }
  auto line = [&](const std::vector<std::string>& cells) {
    std::string out;
    for (size_t c = 0; c < ncols; ++c) {
      std::string cell = cells[c];
      std::string pad(width[c] - cell.size(), ' ');
      out += c < 2 ? cell + pad : pad + cell;  // names left, numbers right
      out += c + 1 < ncols ? "  " : "";
    }
    return out;
  };
  std::string out = line(header) + "\n";
  for (size_t i = 0; i < rows.size(); ++i) {
    std::string l = line(rows[i]);
    if (failed[i] && style.color) l = "\033[31m" + l + "\033[0m";
    out += l + "\n";
    if (failed[i] && summary["algorithms"][i].contains("error") &&
        summary["algorithms"][i]["error"].is_string()) {
      std::string err = "  " + rows[i][0] + ": " +
                        printable(summary["algorithms"][i]["error"].get<std::string>()) + "\n";
      out += style.color ? "\033[31m" + err + "\033[0m" : err;
    }
    for (const auto& w : warnings[i]) {
      const std::string l2 = "  " + rows[i][0] + ": warning: " + w + "\n";
      out += style.color ? "\033[33m" + l2 + "\033[0m" : l2;
    }
  }
  // What stopped the run as a whole (a result file that could not be written, a measurement
  // that failed), and a run that never finished.
  const std::string run_status = text(summary, "status", "");
  if (summary.contains("error") && summary["error"].is_string()) {
    const std::string err = "run failed: " + printable(summary["error"].get<std::string>()) + "\n";
    out += style.color ? "\033[31m" + err + "\033[0m" : err;
  } else if (run_status == "running") {
    out += "(the run did not finish: still running, or its runner was killed)\n";
  }
  if (summary.contains("algorithms") && summary["algorithms"].is_array()) out += sensors_line(summary["algorithms"]);
  if (!any_energy) out += "(no energy measured: run with --power on a board with sensors)\n";
  for (size_t i = 0; i < rows.size(); ++i) {
    const auto& a = summary["algorithms"][i];
    const std::string rails = a.contains("energy") ? partial_rails(a["energy"]) : "";
    if (!rails.empty()) out += "  " + rows[i][0] + ": no energy total (a rail stopped); measured: " + rails + "\n";
  }
  return out;
}

}  // namespace slamperf::summary
