// The parent's reporters of frame records: frames.csv (one row per processed frame and
// algorithm), <alias>.tum, <alias>.phases.csv and <alias>.concurrent.csv (work of concurrent
// phases, created at its first row), each line written once as it arrives; plus
// the per-frame table of --log-frames on stdout and the progress line on a terminal.
// frames.csv's columns are fixed when it is created (the measurements' columns are known
// before the first frame), so no file is ever rewritten. A write fault (full disk, I/O error)
// stops the writing, not the run: the files keep every complete row before it (a frame is in
// all of its files or in none), and error() says which file failed and why.
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "runner/common/checked_file.h"
#include "runner/run/child_protocol.h"

namespace slamperf::run {

class ResultsWriter {
 public:
  // Creates frames.csv with its header: the fixed columns, then `measurement_columns`.
  ResultsWriter(const std::filesystem::path& output_dir, std::vector<std::string> measurement_columns,
                bool log_frames, bool progress);
  ~ResultsWriter();
  ResultsWriter(const ResultsWriter&) = delete;
  ResultsWriter& operator=(const ResultsWriter&) = delete;

  // Called when an algorithm's child reports its phases and measurement columns: opens its
  // <alias>.tum, and <alias>.phases.csv when it declared phases.
  void begin_algorithm(const std::string& alias, const std::vector<std::string>& phases,
                       const std::vector<std::string>& counters, int64_t frames_in_window);
  void frame(const FrameRecordWire& record, std::span<const int64_t> phases,
             std::span<const int64_t> counters);
  // One ended piece of work of the concurrent phase `phase`, started during frame w.frame.
  void concurrent(const ConcurrentPhaseWire& w, const std::string& phase);
  void end_algorithm();

  std::filesystem::path trajectory_path(const std::string& alias) const;
  std::filesystem::path phases_path(const std::string& alias) const;
  std::filesystem::path concurrent_path(const std::string& alias) const;
  // The first write fault ("cannot write 'out/frames.csv': No space left on device"), or empty.
  const std::string& error() const { return error_; }
  // Frames of the current (or last) algorithm that are in all of its files.
  int64_t frames_written() const { return frames_written_; }

 private:
  void progress(bool final);
  void append_line(AppendFile& file, const std::vector<std::string>& cells);
  void record_error(const std::string& message);
  void close_algorithm_files();

  std::filesystem::path dir_, csv_path_;
  bool log_frames_, progress_;
  AppendFile csv_, tum_, phases_, concurrent_;
  std::string error_;
  std::vector<std::string> measurement_cols_;
  std::vector<int> counter_map_;  // measurement column -> index in this algorithm's values
  size_t phase_count_ = 0;
  std::string alias_, line_;
  int64_t frames_in_window_ = 0, frames_done_ = 0, frames_written_ = 0, started_ns_ = 0, last_progress_ns_ = 0;
};

// Unit quaternion (x y z w, w >= 0) of the rotation part of a row-major 4x4.
void rotation_to_quaternion(const double T[16], double q[4]);

}  // namespace slamperf::run
