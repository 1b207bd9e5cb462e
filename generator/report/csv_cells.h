// The cells of the CSVs the simulator writes (run_<k>.csv, sweep_samples.csv),
// read fast: a run of the surface vessel writes 240,000 rows, and the plots and
// the report each read them back.
#pragma once
#include <charconv>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

namespace nhgen {

// The line's cells between commas (views into `line`).
inline void split_cells(std::string_view line, std::vector<std::string_view>& cells) {
  cells.clear();
  for (size_t start = 0;;) {
    const size_t comma = line.find(',', start);
    if (comma == std::string_view::npos) {
      cells.push_back(line.substr(start));
      return;
    }
    cells.push_back(line.substr(start, comma - start));
    start = comma + 1;
  }
}

// A cell's number as std::strtod reads it: std::from_chars where it reads the
// whole cell (the same value, several times faster), else strtod itself.
inline double cell_number(std::string_view cell) {
  double v = 0;
  const auto r = std::from_chars(cell.data(), cell.data() + cell.size(), v);
  if (r.ec == std::errc() && r.ptr == cell.data() + cell.size()) return v;
  return std::strtod(std::string(cell).c_str(), nullptr);
}

}  // namespace nhgen
