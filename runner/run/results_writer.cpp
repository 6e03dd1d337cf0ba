#include "runner/run/results_writer.h"

#include <unistd.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cinttypes>
#include <cmath>
#include <cstdio>

#include "runner/common/error.h"
#include "runner/run/csv_cell.h"
#include "runner/run/plugin_host.h"

namespace slamperf::run {
namespace {

const std::vector<std::string> kBefore = {"algorithm", "frame", "timestamp_ns", "begin_ns", "end_ns",
                                          "duration_s", "cpu_s", "thread_cpu_s"};
const std::vector<std::string> kAfter = {"heap_bytes", "heap_peak_bytes", "rss_bytes", "gpu_bytes",
                                         "status", "tx", "ty", "tz", "qx", "qy", "qz", "qw"};

void add_int(std::string& s, int64_t v) {
  char buf[32];
  int n = std::snprintf(buf, sizeof buf, "%" PRId64, v);
  s.append(buf, static_cast<size_t>(n));
}
void add_opt(std::string& s, int64_t v) {
  if (v >= 0) add_int(s, v);
}
// Seconds: 9 significant digits; poses: 17 (round-trip).
void add_num(std::string& s, double v, bool full = false) {
  char buf[40];
  int n = full ? std::snprintf(buf, sizeof buf, "%.17g", v) : std::snprintf(buf, sizeof buf, "%.9g", v);
  s.append(buf, static_cast<size_t>(n));
}

}  // namespace

void rotation_to_quaternion(const double T[16], double q[4]) {
  Eigen::Matrix3d R;
  R << T[0], T[1], T[2], T[4], T[5], T[6], T[8], T[9], T[10];
  Eigen::Quaterniond quat(R);
  quat.normalize();
  if (quat.w() < 0) quat.coeffs() *= -1;
  q[0] = quat.x();
  q[1] = quat.y();
  q[2] = quat.z();
  q[3] = quat.w();
}

ResultsWriter::ResultsWriter(const std::filesystem::path& output_dir, std::vector<std::string> measurement_columns,
                             bool log_frames, bool progress)
    : dir_(output_dir), csv_path_(output_dir / "frames.csv"), log_frames_(log_frames), progress_(progress),
      measurement_cols_(std::move(measurement_columns)) {
  if (!csv_.open(csv_path_, true)) throw UserError(csv_.error());
  line_.reserve(1024);
  std::vector<std::string> header = kBefore;
  header.insert(header.end(), kAfter.begin(), kAfter.end());
  header.insert(header.end(), measurement_cols_.begin(), measurement_cols_.end());
  append_line(csv_, header);  // a fault here fails the run's first algorithm (error())
}

ResultsWriter::~ResultsWriter() = default;

void ResultsWriter::record_error(const std::string& message) {
  if (error_.empty()) error_ = message;
}

void ResultsWriter::append_line(AppendFile& file, const std::vector<std::string>& cells) {
  line_.clear();
  for (size_t i = 0; i < cells.size(); ++i) {
    if (i) line_ += ',';
    append_csv_cell(line_, cells[i]);
  }
  line_ += '\n';
  if (!file.append(line_)) record_error(file.error());
}

std::filesystem::path ResultsWriter::trajectory_path(const std::string& alias) const {
  return dir_ / (alias + ".tum");
}

std::filesystem::path ResultsWriter::phases_path(const std::string& alias) const {
  return dir_ / (alias + ".phases.csv");
}

std::filesystem::path ResultsWriter::concurrent_path(const std::string& alias) const {
  return dir_ / (alias + ".concurrent.csv");
}

void ResultsWriter::close_algorithm_files() {
  for (AppendFile* f : {&tum_, &phases_, &concurrent_})
    if (f->is_open() && !f->close()) record_error(f->error());
}

void ResultsWriter::begin_algorithm(const std::string& alias, const std::vector<std::string>& phases,
                                    const std::vector<std::string>& counters, int64_t frames_in_window) {
  counter_map_.assign(measurement_cols_.size(), -1);
  for (size_t i = 0; i < measurement_cols_.size(); ++i)
    for (size_t k = 0; k < counters.size(); ++k)
      if (counters[k] == measurement_cols_[i]) counter_map_[i] = static_cast<int>(k);
  alias_ = alias;
  phase_count_ = phases.size();
  close_algorithm_files();
  if (error_.empty() && !tum_.open(trajectory_path(alias), true)) record_error(tum_.error());
  if (error_.empty() && !phases.empty()) {
    if (!phases_.open(phases_path(alias), true)) {
      record_error(phases_.error());
    } else {
      std::vector<std::string> header = {"frame"};
      for (const auto& p : phases) header.push_back("phase_" + p + "_s");
      append_line(phases_, header);
    }
  }
  frames_in_window_ = frames_in_window;
  frames_done_ = 0;
  frames_written_ = 0;
  started_ns_ = monotonic_ns();
  last_progress_ns_ = 0;
  if (log_frames_) {
    std::printf("# %s\n", alias.c_str());
    std::printf("%-8s %-20s %-12s %-10s %-14s %-14s %s\n", "frame", "timestamp", "duration_s",
                "cpu_s", "heap_peak_B", "rss_B", "status");
    std::fflush(stdout);
  }
}

void ResultsWriter::frame(const FrameRecordWire& r, std::span<const int64_t> phases,
                          std::span<const int64_t> counters) {
  double q[4];
  rotation_to_quaternion(r.T_world_body, q);
  const double t[3] = {r.T_world_body[3], r.T_world_body[7], r.T_world_body[11]};
  const char* status = to_string(static_cast<FrameStatus>(r.status));

  line_.clear();
  append_csv_cell(line_, alias_);
  for (int64_t v : {r.frame, r.timestamp_ns, r.begin_ns, r.end_ns}) {
    line_ += ',';
    add_int(line_, v);
  }
  line_ += ',';
  add_num(line_, static_cast<double>(r.end_ns - r.begin_ns) / 1e9);
  line_ += ',';
  add_num(line_, static_cast<double>(r.cpu_ns) / 1e9);
  line_ += ',';
  add_num(line_, static_cast<double>(r.thread_cpu_ns) / 1e9);
  for (int64_t v : {r.heap_bytes, r.heap_peak_bytes, r.rss_bytes, r.gpu_bytes}) {
    line_ += ',';
    add_opt(line_, v);
  }
  line_ += ',';
  line_ += status;
  for (double v : {t[0], t[1], t[2], q[0], q[1], q[2], q[3]}) {
    line_ += ',';
    add_num(line_, v, true);
  }
  for (int k : counter_map_) {
    line_ += ',';
    if (k >= 0 && static_cast<size_t>(k) < counters.size() && counters[k] != -1) add_int(line_, counters[k]);
  }
  line_ += '\n';
  const size_t csv_end = line_.size();
  if (phases_.is_open()) {
    add_int(line_, r.frame);
    for (size_t k = 0; k < phase_count_; ++k) {
      line_ += ',';
      if (k < phases.size()) add_num(line_, static_cast<double>(phases[k]) / 1e9);
    }
    line_ += '\n';
  }
  // Every file gets the frame, or none: a failed line takes the frame's earlier lines back.
  if (error_.empty()) {
    const int64_t csv_before = csv_.size(), tum_before = tum_.size();
    char tum_line[384];
    const int n = std::snprintf(tum_line, sizeof tum_line,
                                "%" PRId64 ".%09" PRId64 " %.17g %.17g %.17g %.17g %.17g %.17g %.17g\n",
                                r.timestamp_ns / 1000000000, r.timestamp_ns % 1000000000, t[0], t[1], t[2],
                                q[0], q[1], q[2], q[3]);
    const std::string_view csv_row(line_.data(), csv_end), phases_row(line_.data() + csv_end, line_.size() - csv_end);
    if (!csv_.append(csv_row)) {
      record_error(csv_.error());
    } else if (!tum_.append({tum_line, static_cast<size_t>(std::clamp(n, 0, static_cast<int>(sizeof tum_line) - 1))})) {
      record_error(tum_.error());
      csv_.truncate_to(csv_before);
    } else if (phases_.is_open() && !phases_.append(phases_row)) {
      record_error(phases_.error());
      csv_.truncate_to(csv_before);
      tum_.truncate_to(tum_before);
    } else {
      ++frames_written_;
    }
  }

  if (log_frames_) {
    std::printf("%-8" PRId64 " %-20.9f %-12.6f %-10.6f %-14" PRId64 " %-14" PRId64 " %s\n", r.frame,
                static_cast<double>(r.timestamp_ns) / 1e9, static_cast<double>(r.end_ns - r.begin_ns) / 1e9,
                static_cast<double>(r.cpu_ns) / 1e9, r.heap_peak_bytes, r.rss_bytes, status);
    std::fflush(stdout);
  }
  ++frames_done_;
  progress(false);
}

void ResultsWriter::progress(bool final) {
  if (!progress_) return;
  int64_t now = monotonic_ns();
  if (!final && now - last_progress_ns_ < 100000000) return;
  last_progress_ns_ = now;
  double elapsed = static_cast<double>(now - started_ns_) / 1e9;
  double fps = elapsed > 0 ? static_cast<double>(frames_done_) / elapsed : 0;
  double eta = fps > 0 ? static_cast<double>(frames_in_window_ - frames_done_) / fps : 0;
  int width = 30;
  int filled = frames_in_window_ > 0 ? static_cast<int>(width * frames_done_ / frames_in_window_) : 0;
  filled = std::clamp(filled, 0, width);
  std::fprintf(stderr, "\r%-16s [%s%s] frame %" PRId64 "/%" PRId64 "  %7.1f fps  ETA %5.0f s ", alias_.c_str(),
               std::string(static_cast<size_t>(filled), '#').c_str(),
               std::string(static_cast<size_t>(width - filled), ' ').c_str(), frames_done_,
               frames_in_window_, fps, eta);
  if (final) std::fputc('\n', stderr);
  std::fflush(stderr);
}

void ResultsWriter::concurrent(const ConcurrentPhaseWire& w, const std::string& phase) {
  if (!error_.empty()) return;
  if (!concurrent_.is_open()) {
    if (!concurrent_.open(concurrent_path(alias_), true)) return record_error(concurrent_.error());
    append_line(concurrent_, {"frame", "phase", "seconds"});
  }
  line_.clear();
  add_int(line_, w.frame);
  line_ += ',';
  append_csv_cell(line_, phase);
  line_ += ',';
  add_num(line_, static_cast<double>(w.ns) / 1e9);
  line_ += '\n';
  if (error_.empty() && !concurrent_.append(line_)) record_error(concurrent_.error());
}

void ResultsWriter::end_algorithm() {
  close_algorithm_files();
  if (alias_.size()) progress(true);
}

}  // namespace slamperf::run
