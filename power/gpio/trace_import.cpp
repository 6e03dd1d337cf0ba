#include "power/gpio/trace_import.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <sstream>

#include "power/attribution/energy_curve.h"
#include "runner/common/error.h"

namespace slamperf::power {

namespace {

std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  bool quoted = false;
  for (char c : line) {
    if (c == '"') quoted = !quoted;
    else if (c == ',' && !quoted) out.push_back(cell), cell.clear();
    else if (c != '\r') cell += c;
  }
  out.push_back(cell);
  return out;
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  while (!s.empty() && (s.front() == ' ' || s.front() == '#')) s.erase(s.begin());
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s;
}

int find_column(const std::vector<std::string>& header, std::initializer_list<const char*> names) {
  for (size_t i = 0; i < header.size(); ++i)
    for (const char* n : names)
      if (lower(header[i]) == n) return static_cast<int>(i);
  return -1;
}

double number(const std::string& cell, const std::filesystem::path& file, size_t line) {
  try {
    size_t used = 0;
    double v = std::stod(cell, &used);
    if (used == 0) throw std::invalid_argument(cell);
    return v;
  } catch (const std::logic_error&) {
    throw UserError(file.string() + ":" + std::to_string(line) + ": not a number: '" + cell + "'");
  }
}

}  // namespace

MeterTrace read_meter_trace(const std::filesystem::path& csv) {
  std::ifstream in(csv);
  if (!in) throw UserError(csv.string() + ": cannot open trace");
  std::string line;
  if (!std::getline(in, line)) throw UserError(csv.string() + ": empty trace");
  const auto header = split_csv(line);
  const int t = find_column(header, {"time", "time_s", "t", "timestamp"});
  const int p = find_column(header, {"power", "power_w", "p"});
  const int i = find_column(header, {"current", "current_a", "i"});
  const int v = find_column(header, {"voltage", "voltage_v", "v"});
  const int m = find_column(header, {"gpio", "marker", "gpi0", "in0"});
  if (t < 0 || m < 0 || (p < 0 && (i < 0 || v < 0)))
    throw UserError(csv.string() + ":1: header needs a time column (time|time_s|t), power (power|power_w) "
                    "or current+voltage (current|current_a, voltage|voltage_v), and the marker (gpio|marker|gpi0|in0)");
  MeterTrace trace;
  for (size_t n = 2; std::getline(in, line); ++n) {
    if (line.empty()) continue;
    const auto cells = split_csv(line);
    const int need = std::max({t, p, i, v, m});
    if (static_cast<int>(cells.size()) <= need)
      throw UserError(csv.string() + ":" + std::to_string(n) + ": expected " + std::to_string(need + 1) +
                      " columns, found " + std::to_string(cells.size()));
    const double time = number(cells[static_cast<size_t>(t)], csv, n);
    if (!trace.t_s.empty() && time <= trace.t_s.back())
      throw UserError(csv.string() + ":" + std::to_string(n) + ": time does not increase");
    trace.t_s.push_back(time);
    trace.power_w.push_back(p >= 0 ? number(cells[static_cast<size_t>(p)], csv, n)
                                   : number(cells[static_cast<size_t>(i)], csv, n) *
                                         number(cells[static_cast<size_t>(v)], csv, n));
    trace.marker.push_back(number(cells[static_cast<size_t>(m)], csv, n) >= 0.5 ? 1 : 0);
  }
  if (trace.t_s.size() < 2) throw UserError(csv.string() + ": fewer than two samples");
  return trace;
}

std::vector<RunFrame> read_run_frames(const std::filesystem::path& frames_csv) {
  std::ifstream in(frames_csv);
  if (!in) throw UserError(frames_csv.string() + ": cannot open (is --run a slamperf run directory?)");
  std::string line;
  std::getline(in, line);
  const auto header = split_csv(line);
  const int a = find_column(header, {"algorithm"});
  const int f = find_column(header, {"frame"});
  const int b = find_column(header, {"begin_ns"});
  const int e = find_column(header, {"end_ns"});
  if (a < 0 || f < 0 || b < 0 || e < 0)
    throw UserError(frames_csv.string() + ":1: needs columns algorithm, frame, begin_ns, end_ns");
  std::vector<RunFrame> frames;
  for (size_t n = 2; std::getline(in, line); ++n) {
    if (line.empty()) continue;
    const auto c = split_csv(line);
    if (static_cast<int>(c.size()) <= std::max({a, f, b, e}))
      throw UserError(frames_csv.string() + ":" + std::to_string(n) + ": too few columns");
    RunFrame r;
    r.algorithm = c[static_cast<size_t>(a)];
    r.frame = c[static_cast<size_t>(f)];
    try {
      r.begin_ns = std::stoll(c[static_cast<size_t>(b)]);
      r.end_ns = std::stoll(c[static_cast<size_t>(e)]);
    } catch (const std::logic_error&) {
      throw UserError(frames_csv.string() + ":" + std::to_string(n) + ": bad begin_ns/end_ns");
    }
    frames.push_back(r);
  }
  return frames;
}

ImportResult attribute_trace(const MeterTrace& trace, const std::vector<RunFrame>& frames,
                             const std::string& trace_name) {
  // Edges, timed midway between the samples on either side.
  std::vector<double> rising, falling;
  for (size_t k = 1; k < trace.t_s.size(); ++k) {
    if (trace.marker[k] == trace.marker[k - 1]) continue;
    const double at = 0.5 * (trace.t_s[k] + trace.t_s[k - 1]);
    (trace.marker[k] ? rising : falling).push_back(at);
  }
  if (trace.marker.front() == 1)
    throw UserError(trace_name + ": marker is high at the first sample: start the meter before the run");
  if (rising.size() != frames.size() || falling.size() != frames.size())
    throw UserError(trace_name + ": " + std::to_string(rising.size()) + " rising and " +
                    std::to_string(falling.size()) + " falling marker edges, but the run has " +
                    std::to_string(frames.size()) + " frames (was --gpio-marker given to this run?)");
  if (frames.empty()) throw UserError(trace_name + ": the run has no frames");
  // Least squares meter = offset + scale * board over all 2N edges (board time relative to the
  // first frame, to keep the fit well conditioned).
  const double origin = static_cast<double>(frames.front().begin_ns) * 1e-9;
  std::vector<std::pair<double, double>> pts;
  for (size_t k = 0; k < frames.size(); ++k) {
    pts.emplace_back(static_cast<double>(frames[k].begin_ns) * 1e-9 - origin, rising[k]);
    pts.emplace_back(static_cast<double>(frames[k].end_ns) * 1e-9 - origin, falling[k]);
  }
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (auto [x, y] : pts) sx += x, sy += y, sxx += x * x, sxy += x * y;
  const double n = static_cast<double>(pts.size());
  const double den = n * sxx - sx * sx;
  ImportResult r;
  r.edges = pts.size();
  r.scale = den > 0 ? (n * sxy - sx * sy) / den : 1.0;
  const double offset_rel = (sy - r.scale * sx) / n;
  r.offset_s = offset_rel - r.scale * origin;
  double sq = 0;
  for (auto [x, y] : pts) sq += std::pow(y - (offset_rel + r.scale * x), 2);
  r.residual_rms_s = std::sqrt(sq / n);
  // The meter's power is near-instantaneous at its sampling rate: trapezoid between samples.
  std::vector<Sample> samples(trace.t_s.size());
  for (size_t k = 0; k < samples.size(); ++k)
    samples[k] = {static_cast<int64_t>(std::llround(trace.t_s[k] * 1e9)), trace.power_w[k]};
  // Repeated values are real samples here, not a cached sensor value: keep them all.
  const auto curve = EnergyCurve::build(samples, Reconstruction::trapezoid, 0, 0, false);
  auto to_meter_ns = [&](int64_t board_ns) {
    const double x = static_cast<double>(board_ns) * 1e-9 - origin;
    return static_cast<int64_t>(std::llround((offset_rel + r.scale * x) * 1e9));
  };
  for (const auto& f : frames)
    r.frame_joules.push_back(curve.energy_between(to_meter_ns(f.begin_ns), to_meter_ns(f.end_ns)));
  return r;
}

}  // namespace slamperf::power
