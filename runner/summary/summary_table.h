// The compact per-algorithm table shown at the end of every `slamperf run` (and by
// `slamperf summary <outdir>`), rendered from summary.json.
#pragma once

#include <nlohmann/json.hpp>

#include <cstdio>
#include <string>

namespace slamperf::summary {

struct TableStyle {
  bool color = false;  // ANSI colours: failures in red
};

// One row per algorithm: frames ok/lost, fps (from the median frame time), p95 frame time,
// ATE RMSE, RPE, peak heap/RSS, GPU memory and, when measured, energy per frame (median),
// mean power of the board's total scope and dynamic energy, each with its unit.
std::string render_table(const nlohmann::json& summary, const TableStyle& style = {});

// True when `stream` is a terminal that supports colour (and NO_COLOR is not set).
bool supports_color(std::FILE* stream);

}  // namespace slamperf::summary
