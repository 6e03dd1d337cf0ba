// The frames of every algorithm, kept by a measurement that computes per-frame values after
// the frames (energy integrated from power samples, board GPU memory polled beside them) and
// writes them as a file of its own keyed by algorithm and frame, once, after the run.
#pragma once

#include <filesystem>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "runner/run/measurement.h"

namespace slamperf::run {

class FrameLog {
 public:
  void add(const std::string& alias, std::span<const FrameInterval> frames);
  // Every algorithm's frames, in run order.
  const std::vector<FrameInterval>& frames() const { return frames_; }
  std::vector<FrameInterval> frames_of(const std::string& alias) const;
  // Writes `path` atomically (checked): the header "algorithm,frame,<columns>", then one row
  // per frame of frames(), `cells(k)` giving the cells of the k-th.
  void write_csv(const std::filesystem::path& path, const std::vector<std::string>& columns,
                 const std::function<std::vector<std::string>(size_t)>& cells) const;

 private:
  std::vector<std::string> aliases_;
  std::vector<size_t> alias_of_;  // frames_[k] belongs to aliases_[alias_of_[k]]
  std::vector<FrameInterval> frames_;
};

}  // namespace slamperf::run
