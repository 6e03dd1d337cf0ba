// DIR/trials.csv, the single source of truth of a campaign: one row per finished trial
// (trial, status, reason, one column per objective, param.<name> per explored parameter,
// run_dir), appended whole and flushed as each trial ends. Reading it back ignores a last
// line that a kill cut short (no line end) and cuts it off before the next row is appended.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "runner/common/checked_file.h"

namespace slamperf::explore {

struct TrialRow {
  int64_t trial = 0;
  bool ok = false;  // status: ok | infeasible
  std::string reason;
  std::vector<std::optional<double>> values;  // one per objective column
  std::vector<std::string> params;            // one per param column
  std::string run_dir;                        // relative to the campaign folder
};

// Quotes a CSV field when it holds a comma, a quote or a line break.
std::string csv_field(const std::string& text);
// Splits one CSV line (RFC 4180 quoting); throws UserError naming `where` on a broken quote.
std::vector<std::string> split_csv_line(const std::string& line, const std::string& where);

class TrialsTable {
 public:
  // Opens (creating with its header) `path`; an existing file must have exactly this header.
  // Throws UserError naming the file and line.
  TrialsTable(const std::filesystem::path& path, std::vector<std::string> objective_columns,
              std::vector<std::string> param_columns);

  const std::vector<std::string>& header() const { return header_; }
  const std::map<int64_t, TrialRow>& rows() const { return rows_; }
  const TrialRow* find(int64_t trial) const;
  // Appends `row` (written whole, or the write error thrown naming the file).
  void append(const TrialRow& row);

 private:
  std::filesystem::path path_;
  std::vector<std::string> header_;
  size_t n_objectives_ = 0;
  std::map<int64_t, TrialRow> rows_;
  AppendFile file_;
};

}  // namespace slamperf::explore
