// A run's CSV (run_<k>.csv) read for its plots: every row is counted and its
// last cell (the mode) read, but only the rows a plot shows are parsed. A run
// of the surface vessel writes 240,000 rows and a plot shows about 1,500:
// parsing all of them was most of the time nhgen spent after the simulation.
#pragma once
#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace nhgen {

struct ThinnedCsv {
  std::vector<std::string> head;          // the header's cells
  size_t rows = 0;                        // data rows in the file, kept or not
  std::vector<size_t> kept;               // the kept rows' positions (0: the first data row)
  std::vector<char> changed;              // per kept row: its last cell differs from the row before's (row 0: true)
  std::vector<std::vector<double>> cols;  // one per header cell: the kept rows' values (NaN: missing or empty)
};

// Whether data row i of n is kept; `changed`: its last cell differs from the
// previous row's, compared as numbers (NaN differs from everything).
using KeepRow = std::function<bool(size_t i, size_t n, bool changed)>;

// Cells as std::strtod reads them (csv_cells.h). A missing file or one without
// a header gives no head and no rows.
ThinnedCsv read_thinned_csv(const std::filesystem::path& path, const KeepRow& keep);

}  // namespace nhgen
