#include "report/thinned_csv.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string_view>

#include "report/csv_cells.h"

namespace nhgen {

namespace {

// The whole file in one read (a run's CSV is tens of megabytes at most:
// csv.hpp's row limit); empty when it cannot be read.
std::string slurp(const std::filesystem::path& path) {
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(path.c_str(), "rb"), &std::fclose);
  std::string s;
  if (!f) return s;
  char buf[1 << 16];
  for (size_t got; (got = std::fread(buf, 1, sizeof buf, f.get())) > 0;) s.append(buf, got);
  return s;
}

// The lines of `text` from `from` on, without their '\n' (a last line
// without one counts, an empty end does not).
template <class F>
void for_each_line(std::string_view text, size_t from, F&& f) {
  while (from < text.size()) {
    const char* nl = static_cast<const char*>(std::memchr(text.data() + from, '\n', text.size() - from));
    const size_t end = nl ? static_cast<size_t>(nl - text.data()) : text.size();
    f(text.substr(from, end - from));
    from = end + 1;
  }
}

double cell_or_nan(std::string_view v) { return v.empty() ? NAN : cell_number(v); }

}  // namespace

ThinnedCsv read_thinned_csv(const std::filesystem::path& path, const KeepRow& keep) {
  ThinnedCsv c;
  const std::string text = slurp(path);
  const size_t header_end = text.find('\n');
  if (text.empty() || header_end == 0) return c;
  const std::string_view all(text);
  std::vector<std::string_view> cells;
  split_cells(all.substr(0, header_end == std::string::npos ? text.size() : header_end), cells);
  for (std::string_view h : cells) c.head.emplace_back(h);
  if (header_end == std::string::npos) return c;
  c.cols.resize(c.head.size());
  const size_t last = c.head.size() - 1;
  for_each_line(all, header_end + 1, [&](std::string_view) { ++c.rows; });
  size_t i = 0;
  double previous = NAN;
  for_each_line(all, header_end + 1, [&](std::string_view line) {
    // the cell in the header's last column, without splitting the line
    size_t start = 0;
    bool present = true;
    for (size_t k = 0; k < last && present; ++k) {
      const size_t comma = line.find(',', start);
      present = comma != std::string_view::npos;
      start = comma + 1;
    }
    const std::string_view watched = present ? line.substr(start, line.find(',', start) - start) : std::string_view();
    const double value = cell_or_nan(watched);
    const bool changed = i == 0 || !(value == previous);
    previous = value;
    if (keep(i, c.rows, changed)) {
      split_cells(line, cells);
      for (size_t k = 0; k < c.head.size(); ++k) c.cols[k].push_back(cell_or_nan(k < cells.size() ? cells[k] : ""));
      c.kept.push_back(i);
      c.changed.push_back(changed);
    }
    ++i;
  });
  return c;
}

}  // namespace nhgen
