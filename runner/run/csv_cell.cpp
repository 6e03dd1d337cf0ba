#include "runner/run/csv_cell.h"

namespace slamperf::run {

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

}  // namespace slamperf::run
