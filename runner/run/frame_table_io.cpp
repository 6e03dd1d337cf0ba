#include "run/frame_table_io.h"

#include <cstdio>
#include <fstream>

#include "common/error.h"
#include "common/checked_file.h"

namespace slamperf::run {
namespace {

std::vector<std::string> parse_line(const std::string& line, const std::filesystem::path& path,
                                    size_t line_no) {
  std::vector<std::string> cells(1);
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        cells.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        cells.back() += c;
      }
    } else if (c == '"' && cells.back().empty()) {
      quoted = true;
    } else if (c == ',') {
      cells.emplace_back();
    } else {
      cells.back() += c;
    }
  }
  if (quoted) throw UserError(path.string() + ":" + std::to_string(line_no) + ": unterminated quote");
  return cells;
}

}  // namespace

int FrameTable::column(const std::string& name) const {
  for (size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return static_cast<int>(i);
  return -1;
}

void FrameTable::add_column(const std::string& name, std::vector<std::string> values) {
  SLAMPERF_CHECK(values.size() == rows.size());
  SLAMPERF_CHECK(column(name) < 0);
  header.push_back(name);
  for (size_t i = 0; i < rows.size(); ++i) rows[i].push_back(std::move(values[i]));
}

void append_csv_cell(std::string& line, const std::string& cell) {
  if (cell.find_first_of(",\"\n\r") == std::string::npos) {
    line += cell;
    return;
  }
  line += '"';
  for (char c : cell) {
    if (c == '"') line += '"';
    line += c;
  }
  line += '"';
}

FrameTable load_frame_table(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw UserError("cannot read '" + path.string() + "'");
  FrameTable table;
  std::string line;
  size_t line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty()) continue;
    auto cells = parse_line(line, path, line_no);
    if (table.header.empty()) {
      table.header = std::move(cells);
      continue;
    }
    if (cells.size() != table.header.size())
      throw UserError(path.string() + ":" + std::to_string(line_no) + ": " +
                      std::to_string(cells.size()) + " cells, header has " +
                      std::to_string(table.header.size()));
    table.rows.push_back(std::move(cells));
  }
  return table;
}

void save_frame_table_atomic(const FrameTable& table, const std::filesystem::path& path) {
  std::string content;
  auto add_row = [&](const std::vector<std::string>& cells) {
    for (size_t i = 0; i < cells.size(); ++i) {
      if (i) content += ',';
      append_csv_cell(content, cells[i]);
    }
    content += '\n';
  };
  add_row(table.header);
  for (const auto& row : table.rows) add_row(row);
  write_file_atomic(path, content);
}

}  // namespace slamperf::run
