#include "runner/run/providers/frame_log.h"

#include "runner/common/checked_file.h"
#include "runner/run/csv_cell.h"

namespace slamperf::run {

void FrameLog::add(const std::string& alias, std::span<const FrameInterval> frames) {
  aliases_.push_back(alias);
  frames_.insert(frames_.end(), frames.begin(), frames.end());
  alias_of_.resize(frames_.size(), aliases_.size() - 1);
}

std::vector<FrameInterval> FrameLog::frames_of(const std::string& alias) const {
  std::vector<FrameInterval> mine;
  for (size_t k = 0; k < frames_.size(); ++k)
    if (aliases_[alias_of_[k]] == alias) mine.push_back(frames_[k]);
  return mine;
}

void FrameLog::write_csv(const std::filesystem::path& path, const std::vector<std::string>& columns,
                         const std::function<std::vector<std::string>(size_t)>& cells) const {
  std::string content = "algorithm,frame";
  for (const auto& c : columns) {
    content += ',';
    append_csv_cell(content, c);
  }
  content += '\n';
  for (size_t k = 0; k < frames_.size(); ++k) {
    append_csv_cell(content, aliases_[alias_of_[k]]);
    content += ',' + std::to_string(frames_[k].frame);
    for (const auto& cell : cells(k)) {
      content += ',';
      append_csv_cell(content, cell);
    }
    content += '\n';
  }
  write_file_atomic(path, content);
}

}  // namespace slamperf::run
