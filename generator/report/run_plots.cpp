#include "report/run_plots.h"
#include "report/thinned_csv.h"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

namespace nhgen {

namespace {

struct Series {
  std::string name;
  std::vector<double> y;
};

const char* kColors[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd",
                         "#8c564b", "#e377c2", "#17becf", "#7f7f7f", "#bcbd22"};

std::string fmt_num(double v) { return fmt::format("{:.3g}", v); }

// One panel: axes, min/max labels, one polyline per series.
std::string panel(const std::string& title, const std::vector<double>& t, const std::vector<Series>& series, double x0,
                  double y0, double w, double h, bool log_scale, double reference) {
  double lo = INFINITY, hi = -INFINITY;
  auto tr = [&](double v) { return log_scale ? std::log10(std::max(v, 1e-16)) : v; };
  for (const auto& s : series)
    for (double v : s.y)
      if (std::isfinite(v)) lo = std::min(lo, tr(v)), hi = std::max(hi, tr(v));
  if (log_scale && reference > 0) lo = std::min(lo, tr(reference)), hi = std::max(hi, tr(reference));
  if (!(lo < hi)) lo -= 1, hi += 1;
  const double t0 = t.front(), t1 = std::max(t.back(), t0 + 1e-12);
  auto X = [&](double tv) { return x0 + (tv - t0) / (t1 - t0) * w; };
  auto Y = [&](double v) { return y0 + h - (tr(v) - lo) / (hi - lo) * h; };
  std::string s = fmt::format("<rect x='{}' y='{}' width='{}' height='{}' fill='none' stroke='#444'/>\n", x0, y0, w, h);
  s += fmt::format("<text x='{}' y='{}' font-size='13'>{}</text>\n", x0, y0 - 6, title);
  auto label = [&](double v) { return log_scale ? fmt::format("1e{:.0f}", v) : fmt_num(v); };
  s += fmt::format("<text x='{}' y='{}' font-size='10' text-anchor='end'>{}</text>\n", x0 - 4, y0 + 10, label(hi));
  s += fmt::format("<text x='{}' y='{}' font-size='10' text-anchor='end'>{}</text>\n", x0 - 4, y0 + h, label(lo));
  s += fmt::format("<text x='{}' y='{}' font-size='10'>t = {}</text>\n", x0, y0 + h + 12, fmt_num(t0));
  s += fmt::format("<text x='{}' y='{}' font-size='10' text-anchor='end'>t = {} s</text>\n", x0 + w, y0 + h + 12,
                   fmt_num(t1));
  if (!log_scale && lo < 0 && hi > 0)
    s += fmt::format("<line x1='{}' y1='{:.1f}' x2='{}' y2='{:.1f}' stroke='#bbb'/>\n", x0, Y(0), x0 + w, Y(0));
  if (log_scale && reference > 0)
    s += fmt::format("<line x1='{}' y1='{:.1f}' x2='{}' y2='{:.1f}' stroke='#999' stroke-dasharray='4 3'/>"
                     "<text x='{}' y='{:.1f}' font-size='10' fill='#666'>success radius</text>\n",
                     x0, Y(reference), x0 + w, Y(reference), x0 + 4, Y(reference) - 3);
  for (size_t k = 0; k < series.size(); ++k) {
    std::string pts;
    for (size_t i = 0; i < t.size(); ++i)
      if (std::isfinite(series[k].y[i])) pts += fmt::format("{:.1f},{:.1f} ", X(t[i]), Y(series[k].y[i]));
    const char* c = kColors[k % 10];
    s += fmt::format("<polyline fill='none' stroke='{}' stroke-width='1.3' points='{}'/>\n", c, pts);
    s += fmt::format("<text x='{}' y='{}' font-size='11' fill='{}'>{}</text>\n", x0 + w + 8, y0 + 14 + 14 * k, c,
                     series[k].name);
  }
  return s;
}

}  // namespace

bool write_run_plot(const std::string& csv_path, const std::string& svg_path, const Spec& sys, double radius) {
  // about 1,500 rows at an even stride
  const ThinnedCsv c = read_thinned_csv(csv_path, [](size_t i, size_t n, bool) {
    return i % std::max<size_t>(1, n / 1500) == 0;
  });
  const std::vector<std::string>& header = c.head;
  const size_t n = sys.n(), m = sys.m();
  if (c.kept.empty() || header.size() < 1 + n) return false;
  // inputs: the first columns after the states carrying the input names
  std::vector<size_t> ucol;
  for (size_t j = 0; j < m; ++j)
    for (size_t k = 1 + n; k < header.size(); ++k)
      if (header[k] == sys.input_names[j]) {
        ucol.push_back(k);
        break;
      }
  // the distance to the target, as the report plots it
  const std::vector<double> target = sys.target();
  const bool to_target = std::any_of(target.begin(), target.end(), [](double v) { return v != 0; });
  std::vector<double> t;
  std::vector<Series> xs(n), us(ucol.size()), norm(1);
  norm[0].name = to_target ? "|x - target|" : "|x|";
  for (size_t i = 0; i < n; ++i) xs[i].name = sys.state_names[i];
  for (size_t j = 0; j < ucol.size(); ++j) us[j].name = header[ucol[j]];
  for (size_t r = 0; r < c.kept.size(); ++r) {
    t.push_back(c.cols[0][r]);
    double s = 0;
    for (size_t i = 0; i < n; ++i) {
      const double v = c.cols[1 + i][r];
      xs[i].y.push_back(v);
      const double d = v - (i < target.size() ? target[i] : 0);
      s += d * d;
    }
    norm[0].y.push_back(std::sqrt(s));
    for (size_t j = 0; j < ucol.size(); ++j) us[j].y.push_back(c.cols[ucol[j]][r]);
  }
  std::string svg = "<svg xmlns='http://www.w3.org/2000/svg' width='900' height='760' font-family='sans-serif'>\n"
                    "<rect width='100%' height='100%' fill='white'/>\n";
  svg += fmt::format("<text x='60' y='22' font-size='15'>{}: {}</text>\n", sys.name,
                     std::filesystem::path(csv_path).filename().string());
  svg += panel("state (spec coordinates)", t, xs, 60, 50, 720, 190, false, 0);
  svg += panel("|x| (log scale)", t, norm, 60, 290, 720, 190, true, radius);
  svg += panel("inputs", t, us, 60, 530, 720, 190, false, 0);
  svg += "</svg>\n";
  const std::string tmp = svg_path + fmt::format(".tmp{}", ::getpid());
  {
    std::ofstream out(tmp);
    out << svg;
    if (!out) return false;
  }
  std::filesystem::rename(tmp, svg_path);
  return true;
}

}  // namespace nhgen
