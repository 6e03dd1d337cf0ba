// `slamperf power import`: attributes an external meter's trace (time, current/voltage or
// power, and the recorded GPIO marker line) to the frames of a finished run. Marker edges are
// matched to frame boundaries in order; a least-squares line maps board time to meter time
// (offset and drift), then the meter's power is integrated over each mapped frame
// (docs/power.md, external meters).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace slamperf::power {

struct MeterTrace {
  std::vector<double> t_s;      // meter clock
  std::vector<double> power_w;
  std::vector<int> marker;      // 0/1
};

// CSV with a header naming a time column (time, time_s, t), either power (power, power_w)
// or current and voltage (current/current_a, voltage/voltage_v), and the marker (gpio,
// marker, gpi0, in0). Throws UserError naming the file and line on bad input.
MeterTrace read_meter_trace(const std::filesystem::path& csv);

struct RunFrame {
  std::string algorithm;
  std::string frame;
  int64_t begin_ns = 0, end_ns = 0;
};

// begin_ns/end_ns of every row of <run>/frames.csv, in file order.
std::vector<RunFrame> read_run_frames(const std::filesystem::path& frames_csv);

struct ImportResult {
  double offset_s = 0;          // meter_t = offset + scale * board_t
  double scale = 1;
  double residual_rms_s = 0;    // of the edge fit
  size_t edges = 0;
  std::vector<double> frame_joules;  // one per frame
};

ImportResult attribute_trace(const MeterTrace& trace, const std::vector<RunFrame>& frames,
                             const std::string& trace_name);

}  // namespace slamperf::power
