#include "runner/explore/trials_table.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "runner/common/error.h"
#include "runner/common/printable.h"
#include "runner/explore/search_space.h"

namespace fs = std::filesystem;

namespace slamperf::explore {
namespace {

std::string join_row(const std::vector<std::string>& fields) {
  std::string line;
  for (size_t i = 0; i < fields.size(); ++i) line += (i ? "," : "") + csv_field(fields[i]);
  return line + "\n";
}

}  // namespace

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::vector<std::string> split_csv_line(const std::string& line, const std::string& where) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') fields.back() += '"', ++i;
      else if (c == '"') quoted = false;
      else fields.back() += c;
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      fields.emplace_back();
    } else {
      fields.back() += c;
    }
  }
  if (quoted) throw UserError(where + ": unterminated quote");
  return fields;
}

TrialsTable::TrialsTable(const fs::path& path, std::vector<std::string> objective_columns,
                         std::vector<std::string> param_columns)
    : path_(path), n_objectives_(objective_columns.size()) {
  header_ = {"trial", "status", "reason"};
  header_.insert(header_.end(), objective_columns.begin(), objective_columns.end());
  for (const auto& p : param_columns) header_.push_back("param." + p);
  header_.push_back("run_dir");
  const std::string file = printable(path.string());

  int64_t complete_bytes = 0;
  bool exists = fs::exists(path);
  if (exists) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream buffer;
    buffer << in.rdbuf();
    const std::string text = buffer.str();
    size_t begin = 0;
    int64_t line_no = 0;
    while (begin < text.size()) {
      const size_t end = text.find('\n', begin);
      if (end == std::string::npos) break;  // cut short by a kill: dropped below
      const std::string line = text.substr(begin, end - begin);
      const std::string where = file + ":" + std::to_string(++line_no);
      auto fields = split_csv_line(line, where);
      if (line_no == 1) {
        if (fields != header_)
          throw UserError(where + ": the columns differ from this campaign's (" + join_row(header_).substr(0, 200) +
                          "); was it written by another explore command?");
      } else {
        if (fields.size() != header_.size())
          throw UserError(where + ": " + std::to_string(fields.size()) + " fields, expected " +
                          std::to_string(header_.size()));
        TrialRow row;
        char* stop = nullptr;
        row.trial = std::strtoll(fields[0].c_str(), &stop, 10);
        if (fields[0].empty() || *stop || row.trial < 0) throw UserError(where + ": bad trial number '" + fields[0] + "'");
        if (fields[1] != "ok" && fields[1] != "infeasible") throw UserError(where + ": bad status '" + fields[1] + "'");
        row.ok = fields[1] == "ok";
        row.reason = fields[2];
        for (size_t i = 0; i < n_objectives_; ++i) {
          const std::string& v = fields[3 + i];
          if (v.empty()) {
            row.values.emplace_back();
            continue;
          }
          errno = 0;
          double d = std::strtod(v.c_str(), &stop);
          if (*stop || errno) throw UserError(where + ": bad value '" + v + "' in column " + header_[3 + i]);
          row.values.emplace_back(d);
        }
        row.params.assign(fields.begin() + 3 + static_cast<long>(n_objectives_), fields.end() - 1);
        row.run_dir = fields.back();
        if (!rows_.emplace(row.trial, row).second)
          throw UserError(where + ": trial " + std::to_string(row.trial) + " is recorded twice");
      }
      begin = end + 1;
      complete_bytes = static_cast<int64_t>(begin);
    }
    if (line_no == 0) exists = false;  // not even a complete header: start it again
  }
  if (!file_.open(path, !exists)) throw UserError(file_.error());
  if (!exists) {
    if (!file_.append(join_row(header_))) throw UserError(file_.error());
  } else if (file_.size() != complete_bytes) {
    file_.truncate_to(complete_bytes);
  }
}

const TrialRow* TrialsTable::find(int64_t trial) const {
  auto it = rows_.find(trial);
  return it == rows_.end() ? nullptr : &it->second;
}

void TrialsTable::append(const TrialRow& row) {
  std::string reason = row.reason;
  for (char& c : reason)
    if (c == '\n' || c == '\r') c = ' ';  // one trial, one line
  std::vector<std::string> fields = {std::to_string(row.trial), row.ok ? "ok" : "infeasible", reason};
  for (const auto& v : row.values) fields.push_back(v ? format_value(*v) : "");
  fields.insert(fields.end(), row.params.begin(), row.params.end());
  fields.push_back(row.run_dir);
  if (!file_.append(join_row(fields))) throw UserError(file_.error());
  rows_[row.trial] = row;
}

}  // namespace slamperf::explore
