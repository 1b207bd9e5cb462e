#include "report/html_report.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <stdexcept>

#include "algebra/expr_printer.h"
#include "build/install_layout.h"
#include "build/output_folder.h"
#include "report/mathml.h"
#include "report/csv_cells.h"
#include "report/thinned_csv.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace nhgen {

namespace {

// Rows shown per plotted run: enough for every feature a plot can show on a
// screen; the CSVs keep every sample.
constexpr size_t kPlotRows = 1500;
// Longer equations are folded (they stay in the page, one click away).
constexpr size_t kFoldAt = 1200;
// Sweep samples shown in the scatter and histograms (the first ones by index:
// the same for any thread count); the tables cover every sample.
constexpr size_t kMaxSweepSamples = 20000;

// Fields of the simulator's JSON that may be missing or null (a NaN is written as null).
double number_of(const json& j, const char* key, double fallback = NAN) {
  return j.is_object() && j.contains(key) && j[key].is_number() ? j[key].get<double>() : fallback;
}
long long count_of(const json& j, const char* key) {
  if (!j.is_object() || !j.contains(key) || !j[key].is_number()) return 0;
  if (j[key].is_number_integer()) return j[key].get<long long>();
  const double v = j[key].get<double>();  // a count written as a float: in range, or none
  return std::isfinite(v) && std::abs(v) < 9e18 ? static_cast<long long>(v) : 0;
}
std::string text_of(const json& j, const char* key) {
  return j.is_object() && j.contains(key) && j[key].is_string() ? j[key].get<std::string>() : std::string();
}
std::string num(double v, int digits = 4);
// "1, -2, 0.5236": a list of numbers (a null as NaN)
std::string numbers_text(const json& j, const char* key) {
  std::string o;
  if (j.is_object() && j.contains(key) && j[key].is_array())
    for (const auto& v : j[key]) o += (o.empty() ? "" : ", ") + num(v.is_number() ? v.get<double>() : NAN, 6);
  return o;
}

std::string esc(const std::string& s) { return markup_escape(s); }

std::string slurp(const fs::path& p) {
  std::error_code ec;
  if (!fs::is_regular_file(p, ec))
    throw std::runtime_error(fmt::format("the report's asset {} is missing (reinstall nhgen)", p.string()));
  return read_file(p.string());
}

std::string num(double v, int digits) {
  if (!std::isfinite(v)) return v != v ? "NaN" : (v > 0 ? "∞" : "−∞");
  return fmt::format("{:.{}g}", v, digits);
}

// ---- equations ------------------------------------------------------------------

std::string fold(const std::string& math, size_t chars) {
  if (chars <= kFoldAt) return math;
  return fmt::format("<details class=\"long\"><summary>a long expression ({} characters of text)</summary>{}</details>",
                     chars, math);
}

std::string eq(const std::string& lhs_mathml, const GiNaC::ex& rhs) {
  const std::string text = to_spec_string(rhs);
  return fold(math_equation(lhs_mathml, mathml_text(text)), text.size());
}

std::string eq_name(const std::string& lhs, const GiNaC::ex& rhs) { return eq(mathml_name(lhs), rhs); }

std::string inline_expr(const GiNaC::ex& e) {
  const std::string text = to_spec_string(e);
  return fold(math_inline(mathml_text(text)), text.size());
}

// A vector field as a column: (f_1, ..., f_n)^T.
std::string column(const std::vector<GiNaC::ex>& v) {
  std::string rows;
  size_t chars = 0;
  for (const auto& e : v) {
    const std::string t = to_spec_string(e);
    chars += t.size();
    rows += "<mtr><mtd>" + mathml_text(t) + "</mtd></mtr>";
  }
  return fold("<math display=\"block\"><mtable class=\"vector\">" + rows + "</mtable></math>", chars);
}

std::string field_column(const VectorField& f) { return column(std::vector<GiNaC::ex>(f.begin(), f.end())); }

std::string table(const std::vector<std::string>& head, const std::vector<std::vector<std::string>>& rows,
                  const std::string& cls = "") {
  std::string o = "<table" + (cls.empty() ? "" : " class=\"" + cls + "\"") + "><thead><tr>";
  for (const auto& h : head) o += "<th>" + h + "</th>";
  o += "</tr></thead><tbody>";
  for (const auto& r : rows) {
    o += "<tr>";
    for (const auto& c : r) o += "<td>" + c + "</td>";
    o += "</tr>";
  }
  return o + "</tbody></table>";
}

std::string section(const std::string& id, const std::string& title, const std::string& body) {
  return fmt::format("<section id=\"{}\"><h2>{}</h2>\n{}\n</section>\n", id, esc(title), body);
}

std::string p(const std::string& s) { return "<p>" + s + "</p>"; }

std::string names(const std::vector<std::string>& v) {
  std::string o;
  for (size_t i = 0; i < v.size(); ++i) o += (i ? ", " : "") + math_inline(mathml_name(v[i]));
  return o;
}

// ---- the system -------------------------------------------------------------------

std::string system_section(const Spec& sys, const AnalysisReport& r) {
  const LarcReport& L = r.larc;
  std::string b;
  b += p(fmt::format("States {} ({}), inputs {} ({}).", names(sys.state_names), sys.n(), names(sys.input_names), sys.m()));
  if (!sys.parameters.empty()) {
    std::vector<std::vector<std::string>> rows;
    for (const auto& par : sys.parameters)
      rows.push_back({math_inline(mathml_name(par.name)), inline_expr(par.value)});
    b += "<h3>Parameters</h3>" + table({"parameter", "value"}, rows);
  }
  b += "<h3>Dynamics</h3>";
  std::string lhs = "<mrow><mover><mi>x</mi><mo>.</mo></mover></mrow>";
  b += p(fmt::format("{} = {}{}, with x = ({}).", math_inline(lhs), L.with_drift ? "f(x) + " : "",
                     [&] {
                       std::string s;
                       for (size_t i = 0; i < sys.m(); ++i)
                         s += (i ? " + " : "") + fmt::format("g<sub>{}</sub>(x) {}", i + 1,
                                                            math_inline(mathml_name(sys.input_names[i])));
                       return s;
                     }(),
                     names(sys.state_names)));
  std::vector<std::vector<std::string>> fields;
  for (const auto& g : L.generators) fields.push_back({esc(g.name), field_column(g.readable)});
  b += table({"field", "components"}, fields, "fields");
  if (!L.brackets.empty()) {
    std::vector<std::vector<std::string>> rows;
    for (const auto& br : L.brackets) rows.push_back({esc(br.name), std::to_string(br.depth), field_column(br.readable)});
    b += "<h3>Lie brackets (Philip Hall basis)</h3>" + table({"bracket", "depth", "components"}, rows, "fields");
  }
  std::vector<std::vector<std::string>> rbd;
  for (const auto& [d, rk] : L.rank_by_depth) rbd.push_back({std::to_string(d), std::to_string(rk)});
  b += "<h3>Rank by depth</h3>" + table({"depth", "rank of the fields up to it"}, rbd);
  std::string basis;
  for (size_t i = 0; i < L.basis.size(); ++i) basis += (i ? ", " : "") + esc(L.basis[i]);
  b += p("Basis: " + (basis.empty() ? "none" : basis) + ".");
  if (L.has_determinant) b += p("Determinant of the basis (factored):") + eq("<mi>det</mi>", L.determinant);
  if (!L.singular.empty()) {
    std::vector<std::vector<std::string>> rows;
    for (const auto& f : L.singular) {
      const bool zero = f.kind == SingularFactor::Kind::kZero;
      const std::string in = f.domain_evidence.empty() ? (f.in_domain ? (*f.in_domain ? "yes" : "no") : "undecided")
                                                       : f.domain_evidence;
      std::string status;
      if (!zero) status = "pole: the fields are undefined there";
      else if (f.in_domain == false) status = "outside the domain";
      else if (f.resolved) {
        std::string by;
        for (size_t i = 0; i < f.restored_by.size(); ++i) by += (i ? ", " : "") + f.restored_by[i];
        status = fmt::format("resolved at depth {} by {} ({})", f.resolved_depth, esc(by), esc(f.how));
      } else if (f.invariant) status = "fails: " + esc(f.proof);
      else status = fmt::format("undecided up to depth {}", f.depth_reached);
      rows.push_back({inline_expr(f.readable) + " = 0", zero ? "zero" : "pole", esc(in),
                      status});
    }
    b += "<h3>Singular set</h3>" + table({"factor", "kind", "in the domain", "how it is resolved"}, rows);
  }
  if (!L.equilibria.empty()) {
    std::vector<std::vector<std::string>> rows;
    for (const auto& e : L.equilibria)
      rows.push_back({esc(e.label), fmt::format("{} of {}", e.rank, e.point.size()), std::to_string(e.depth),
                      e.exact ? "exact" : "40 digits"});
    b += "<h3>Rank at named points</h3>" + table({"point", "rank", "depth", "arithmetic"}, rows);
  }
  const char* what = L.with_drift ? "accessibility rank condition" : "LARC (controllability)";
  b += fmt::format("<p class=\"verdict {}\">The {} <b>{}</b>{}</p>", verdict_name(L.verdict), what,
                   verdict_name(L.verdict), L.reason.empty() ? "." : ": " + esc(L.reason));
  b += p(fmt::format("Backing: {} domain samples (seed {}), smallest singular value {}, {} rank-deficient; rank exact at {} "
                     "rational points.",
                     L.samples.count, L.samples.seed, num(L.samples.min_singular_value), L.samples.rank_deficient,
                     L.rank_points));
  for (const auto& n : L.notes) b += p(esc(n));
  if (r.constraints) {
    std::vector<std::vector<std::string>> rows;
    for (const auto& c : r.constraints->each)
      rows.push_back({esc(c.text), c.integrable ? "integrable (holonomic)" : "not integrable"});
    b += "<h3>Constraints</h3>" + table({"constraint", "integrability"}, rows);
  }
  return section("system", "System: " + sys.name, b);
}

std::string chained_section(const Spec& sys, const ChainedForm& c) {
  std::string b;
  b += p(fmt::format("Method: {}, order {}; {}.", esc(c.method), c.order,
                     c.verified ? "verified by substitution (the transformed dynamics are the chained form)"
                                : "<b>not verified</b>"));
  b += "<h3>Coordinates</h3>";
  for (size_t i = 0; i < c.coordinates.size(); ++i)
    b += eq_name(i < c.state_names.size() ? c.state_names[i] : fmt::format("z{}", i + 1), c.coordinates[i]);
  b += "<h3>Input map</h3>";
  for (size_t i = 0; i < c.inputs.size(); ++i)
    b += eq_name(i < c.input_names.size() ? c.input_names[i] : fmt::format("v{}", i + 1), c.inputs[i]);
  if (!c.inverse_inputs.empty()) {
    b += "<h3>Its inverse</h3>";
    for (size_t i = 0; i < c.inverse_inputs.size() && i < sys.m(); ++i) b += eq_name(sys.input_names[i], c.inverse_inputs[i]);
  }
  if (!c.singular.empty()) {
    std::vector<std::vector<std::string>> rows;
    for (const auto& f : c.singular)
      rows.push_back({inline_expr(f.readable) + " = 0", f.kind == SingularFactor::Kind::kZero ? "zero" : "pole",
                      f.in_domain ? (*f.in_domain ? "yes" : "no") : "undecided"});
    b += "<h3>Singular set</h3>" + table({"factor", "kind", "in the domain"}, rows);
  }
  b += p(c.valid_in_domain ? "The transformation is valid in the whole domain."
                           : "The transformation is <b>not</b> valid in the whole domain: runs stop at its singular set.");
  b += p(esc(c.determinants_sampled ? c.sampling_note : "det B and det dΦ/dx factored exactly."));
  return section("chained", "Chained form", b);
}

// ---- the control law ----------------------------------------------------------------

std::string law_body(const Spec& sys, const ControlLaw& law) {
  std::string b;
  b += p(fmt::format("<b>{}</b> ({}). {}", esc(law.title), esc(law.method), esc(law.claim)));
  if (law.thesis_reproduction)
    b += "<p class=\"warn\">A faithful reproduction of the reference thesis' design, not a stabilizer of the real plant: "
         "its V′ &lt; 0 covers the sliding variable and the estimation errors along the thesis' model, not the plant "
         "state (docs/thesis-errata.md).</p>";
  if (!law.common.empty()) {
    b += "<h3>Common definitions</h3>";
    for (const auto& d : law.common) b += eq_name(d.symbol.get_name(), d.value);
  }
  for (const auto& m : law.modes) {
    b += fmt::format("<h3>Mode {}</h3>", esc(m.name)) + p(esc(m.description));
    for (const auto& d : m.definitions) b += eq_name(d.symbol.get_name(), d.value);
    for (size_t i = 0; i < m.inputs.size() && i < sys.m(); ++i) b += eq_name(sys.input_names[i], m.inputs[i]);
    for (size_t i = 0; i < m.internal_rates.size() && i < law.internal.size(); ++i)
      b += eq("<mover>" + mathml_name(law.internal[i].symbol.get_name()) + "<mo>.</mo></mover>",
              m.internal_rates[i]);
    if (!m.transitions.empty()) {
      std::vector<std::vector<std::string>> rows;
      for (const auto& t : m.transitions)
        rows.push_back({esc(t.target), inline_expr(t.guard) + " ≥ 0", esc(t.why)});
      b += table({"to mode", "when", "why"}, rows);
    }
  }
  if (law.steering) {
    std::string hall;
    for (size_t i = 0; i < law.steering->hall.size(); ++i) hall += (i ? ", " : "") + esc(law.steering->hall[i].name);
    b += p(fmt::format("A run-time planner: repeated Lafferriere–Sussmann steering with brackets up to length {} ({}), "
                       "|u| ≤ {} while a segment runs.",
                       law.steering->step, hall, num(law.steering->max_input)));
  }
  if (law.reference) {
    b += "<h3>Reference</h3>";
    for (size_t i = 0; i < law.reference->chained.size(); ++i)
      b += eq(mathml_name(fmt::format("z{}", i + 1)) + "<msub><mi></mi><mi>d</mi></msub>", law.reference->chained[i]);
  }
  if (!law.internal.empty() || !law.latched.empty()) {
    std::vector<std::vector<std::string>> rows;
    for (const auto& v : law.internal)
      rows.push_back({math_inline(mathml_name(v.symbol.get_name())), "integrated", inline_expr(v.initial), esc(v.meaning)});
    for (const auto& v : law.latched)
      rows.push_back({math_inline(mathml_name(v.symbol.get_name())), "latched", inline_expr(v.initial), esc(v.meaning)});
    b += "<h3>Controller states</h3>" + table({"state", "kind", "initial value", "meaning"}, rows);
  }
  if (!law.gains.empty()) {
    std::vector<std::vector<std::string>> rows;
    for (const auto& g : law.gains)
      rows.push_back({esc(g.name), num(g.value, 8), g.from_spec ? "the spec" : "<i>default</i>", esc(g.meaning)});
    b += "<h3>Gains</h3>" + table({"gain", "value", "from", "meaning"}, rows);
  }
  if (!law.certificates.empty()) {
    b += "<h3>Certificates</h3>";
    for (const auto& c : law.certificates) {
      b += fmt::format("<div class=\"cert {}\"><p><b>{}</b>: <span class=\"status\">{}</span>{}</p>", esc(c.status),
                       esc(c.name), esc(c.status), c.exact ? " (exact zero test)" : " (zero test by sampling)");
      if (c.status != "not-claimed") {
        b += eq("<mi>V</mi>", c.V);
        b += eq("<mover><mi>V</mi><mo>.</mo></mover>", c.claimed);
        if (c.status == "residual") b += p("Residual V̇ − claimed:") + eq("<mi>r</mi>", c.residual);
      }
      b += p("Along: " + esc(c.dynamics)) + p("Scope: " + esc(c.scope));
      for (const auto& ch : c.checks) b += p("Check: " + esc(ch));
      b += "</div>";
    }
  }
  for (const auto& n : law.notes) b += "<p class=\"note\">" + esc(n) + "</p>";
  return b;
}

// ---- runs -----------------------------------------------------------------------------

struct Csv {
  size_t rows = 0;  // in the file
  std::vector<std::string> head;
  std::vector<std::vector<double>> cols;
  std::vector<std::vector<std::string>> text;  // columns that are not numbers (sweep outcomes)
};

// text_columns by position: a state may be called "outcome". At most
// max_rows rows are kept; `rows` counts them all.
Csv read_csv(const fs::path& path, const std::set<size_t>& text_columns = {},
             size_t max_rows = std::numeric_limits<size_t>::max()) {
  Csv c;
  std::ifstream f(path);
  std::string line;
  if (!f || !std::getline(f, line)) return c;
  std::stringstream hs(line);
  for (std::string h; std::getline(hs, h, ',');) c.head.push_back(h);
  c.cols.resize(c.head.size());
  c.text.resize(c.head.size());
  std::vector<std::string_view> cells;
  while (std::getline(f, line)) {
    if (c.rows++ >= max_rows) continue;
    split_cells(line, cells);
    for (size_t k = 0; k < c.head.size(); ++k) {
      const std::string_view v = k < cells.size() ? cells[k] : std::string_view();
      if (text_columns.count(k)) c.text[k].emplace_back(v);
      else c.cols[k].push_back(v.empty() ? NAN : cell_number(v));
    }
  }
  return c;
}

json rounded(const std::vector<double>& v, const std::vector<size_t>& rows) {
  json a = json::array();
  for (size_t r : rows) {
    const double x = v[r];
    if (!std::isfinite(x)) {
      a.push_back(nullptr);
      continue;
    }
    const double shown = std::strtod(fmt::format("{:.6g}", x).c_str(), nullptr);
    a.push_back(std::abs(shown) < 1e-300 ? 0.0 : shown);  // subnormals: zero on any plot
  }
  return a;
}

// The rows shown: an even stride, every mode change (the CSV's last column),
// and the last row.
ThinnedCsv read_shown_rows(const fs::path& csv_path) {
  return read_thinned_csv(csv_path, [](size_t i, size_t n, bool mode_changed) {
    const size_t stride = std::max<size_t>(1, (n + kPlotRows - 1) / kPlotRows);
    return i % stride == 0 || (i > 0 && mode_changed) || i + 1 == n;
  });
}

// The two position states and the heading of a system that moves in a plane:
// the spec's report.plane, else x and y with theta / theta0 / psi (psi when
// the states are the Euler angles phi, theta, psi).
std::vector<int> plane_states(const Spec& sys) {
  if (sys.report && !sys.report->plane.empty()) return sys.report->plane;
  const int x = sys.state_index("x"), y = sys.state_index("y");
  if (x < 0 || y < 0) return {};
  std::vector<int> out = {x, y};
  const bool euler = sys.state_index("phi") >= 0 && sys.state_index("theta") >= 0 && sys.state_index("psi") >= 0;
  for (const char* h : euler ? std::vector<const char*>{"psi"} : std::vector<const char*>{"theta", "theta0", "psi"})
    if (sys.state_index(h) >= 0) {
      out.push_back(sys.state_index(h));
      break;
    }
  return out;
}

struct RunData {
  json plot;                // what report.js draws
  json row;                 // the comparison table's row
  std::vector<std::string> warnings;
};

RunData run_data(const Spec& sys, const ControlLaw& law, const json& summary, const json& run, size_t k,
                 const fs::path& csv_path, const std::string& id) {
  RunData d;
  const size_t nx = sys.n(), nu = sys.m(), nmon = law.monitors.size();
  const ThinnedCsv c = read_shown_rows(csv_path);
  const size_t ncol = c.head.size();
  // t, the states, the chained states, the inputs, the monitors, the mode
  const bool readable = ncol >= 2 + nx + nu + nmon;
  const size_t nz = readable ? ncol - 2 - nx - nu - nmon : 0;
  const size_t mode_col = readable ? ncol - 1 : 0;
  std::vector<size_t> rows(readable ? c.kept.size() : 0);  // every row read is shown
  for (size_t r = 0; r < rows.size(); ++r) rows[r] = r;
  const std::vector<double> target = sys.target();
  json plot = {{"id", id}, {"method", law.method}, {"ic", k}};
  if (!readable) d.warnings.push_back(fmt::format("{}: {} is missing or has too few columns: no plots", law.method,
                                                  csv_path.filename().string()));
  if (readable) {
    plot["t"] = rounded(c.cols[0], rows);
    auto group = [&](size_t from, size_t count) {
      json names = json::array(), series = json::array();
      for (size_t j = from; j < from + count; ++j) {
        names.push_back(c.head[j]);
        series.push_back(rounded(c.cols[j], rows));
      }
      return json{{"names", names}, {"series", series}};
    };
    plot["states"] = group(1, nx);
    if (nz) plot["chained"] = group(1 + nx, nz);
    plot["inputs"] = group(1 + nx + nz, nu);
    if (nmon) plot["monitors"] = group(1 + nx + nz + nu, nmon);
    if (!law.reference) {  // |x - target|; a tracking law's norm is to x_d(t), in summary.json
      std::vector<double> norm(rows.size());
      for (size_t i = 0; i < norm.size(); ++i) {
        double s = 0;
        for (size_t j = 0; j < nx; ++j) s += std::pow(c.cols[1 + j][i] - (j < target.size() ? target[j] : 0), 2);
        norm[i] = std::sqrt(s);
      }
      plot["norm"] = rounded(norm, rows);
    }
    json modes = json::array();
    const json mode_names = summary.contains("mode_names") && summary["mode_names"].is_array() ? summary["mode_names"] : json::array();
    for (size_t i = 0; i < rows.size(); ++i)
      if (std::isfinite(c.cols[mode_col][i]) && std::abs(c.cols[mode_col][i]) < 1e6 && c.changed[i]) {
        const int m = static_cast<int>(c.cols[mode_col][i]);
        modes.push_back({{"t", c.cols[0][i]},
                         {"name", m >= 0 && static_cast<size_t>(m) < mode_names.size() ? mode_names[m] : json(m)}});
      }
    plot["modes"] = modes;
  }
  plot["radius"] = number_of(summary, "success_radius", 1e-2);
  plot["plane"] = plane_states(sys);
  d.plot = plot;
  const auto val = [&](const char* key) { return run.contains(key) && run[key].is_number() ? run[key] : json(nullptr); };
  const bool converged = run.contains("converged") && run["converged"].is_boolean() && run["converged"].get<bool>();
  const std::string reason = text_of(run, "reason");
  d.row = {{"method", law.method}, {"ic", k}, {"converged", converged}, {"reason", reason},
           {"final_norm", val("final_norm")}, {"settling_time", val("settling_time")},
           {"control_effort", val("control_effort")}, {"max_abs_input", val("max_abs_input")},
           {"chattering", val("chattering")}, {"run", id}};
  const std::string who = fmt::format("{}, initial condition {}", law.method, k);
  const double near = number_of(run, "time_near_singular", 0), at_limit = number_of(run, "time_at_limit", 0),
               clipped = number_of(run, "time_clipped", 0), t_end = number_of(run, "t_end", 0);
  if (near > 0) d.warnings.push_back(fmt::format("{}: {} s within the singular threshold of the transformation's singular set", who, num(near)));
  if (run.contains("events") && run["events"].is_array())
    for (const auto& e : run["events"]) {
      const std::string kind = text_of(e, "kind");
      d.warnings.push_back(fmt::format("{}: {} at t = {}", who, kind.empty() ? "event" : kind, num(number_of(e, "t"))));
    }
  if (at_limit > 0 || clipped > 0)
    d.warnings.push_back(fmt::format("{}: inputs at their limits for {} s, clipped for {} s", who, num(at_limit), num(clipped)));
  const double tv = number_of(run, "chattering", 0), umax = number_of(run, "max_abs_input", 0);
  // an input that swings across its whole range more than 50 times a second on average
  if (umax > 0 && t_end > 0 && tv / (2 * umax * t_end) > 50)
    d.warnings.push_back(fmt::format("{}: chattering, total variation {} of the inputs ({} full swings a second)", who,
                                     num(tv), num(tv / (2 * umax * t_end), 3)));
  if (!converged) d.warnings.push_back(fmt::format("{}: did not converge ({})", who, reason.empty() ? "not settled" : reason));
  return d;
}

std::string metrics_table(const json& run) {
  auto v = [&](const char* k) { return run.contains(k) && run[k].is_number() ? num(run[k].get<double>()) : "—"; };
  const bool converged = run.contains("converged") && run["converged"].is_boolean() && run["converged"].get<bool>();
  const std::string reason = text_of(run, "reason");
  return table({"converged", "final |x|", "settling time", "control effort", "max |u|", "chattering", "time near singular"},
               {{converged ? "yes" : "<b>no</b>" + (reason.empty() ? std::string() : " (" + esc(reason) + ")"),
                 v("final_norm"), v("settling_time"), v("control_effort"), v("max_abs_input"), v("chattering"),
                 v("time_near_singular")}},
               "metrics");
}

// ---- sweeps ---------------------------------------------------------------------------------

json sweep_data(const Spec& sys, const fs::path& folder, const std::string& id, const std::string& method) {
  // index, the states, the draws, outcome, settling_time, control_effort, max_abs_input, final_norm,
  // t_end, chattering, time_near_singular, steps (by position: a state may be called "outcome")
  const size_t draws = sys.simulation && sys.simulation->sweep ? sys.simulation->sweep->draws().size() : 0;
  const size_t n = sys.n(), oc = n + draws + 1;
  Csv c = read_csv(folder / "sweep_samples.csv", {oc}, kMaxSweepSamples);
  json d = {{"id", id}, {"method", method}, {"state_names", sys.state_names}};
  if (c.head.size() != oc + 9) return d;
  json cols = json::array();
  std::vector<size_t> all(std::min(c.cols[0].size(), kMaxSweepSamples));
  for (size_t i = 0; i < all.size(); ++i) all[i] = i;
  d["total"] = c.rows;
  // the draws are axes to plot against too (the outcome over a parameter's range)
  std::vector<std::string> axis_names = sys.state_names;
  for (size_t j = 1; j <= n + draws; ++j) cols.push_back(rounded(c.cols[j], all));
  for (size_t j = n + 1; j <= n + draws; ++j) axis_names.push_back(c.head[j]);
  d["x0"] = cols;
  d["state_names"] = axis_names;
  std::vector<std::string> kinds;
  json outcome = json::array();
  for (size_t i : all) {
    const std::string& o = c.text[oc][i];
    auto it = std::find(kinds.begin(), kinds.end(), o);
    if (it == kinds.end()) kinds.push_back(o), it = kinds.end() - 1;
    outcome.push_back(it - kinds.begin());
  }
  d["outcomes"] = kinds;
  d["outcome"] = outcome;
  const std::pair<const char*, size_t> metrics[] = {
      {"settling_time", oc + 1}, {"control_effort", oc + 2}, {"final_norm", oc + 4}, {"t_end", oc + 5}};
  for (const auto& [k, col] : metrics) d[k] = rounded(c.cols[col], all);
  std::vector<int> axes = plane_states(sys);
  if (axes.size() < 2) axes = {0, sys.n() > 1 ? 1 : 0};
  d["axes"] = {axes[0], axes[1]};
  return d;
}

std::string sweep_html(const json& s, const std::string& id) {
  std::string b;
  const long long n = count_of(s, "samples"), ok = count_of(s, "successes");
  const json ci = s.value("ci95", json::array());
  const auto bound = [&](size_t i) { return ci.is_array() && ci.size() == 2 && ci[i].is_number() ? ci[i].get<double>() : NAN; };
  b += p(fmt::format("<b>{} of {}</b> converged: success rate {}, 95 % Wilson interval [{}, {}]; seed {}.", ok, n,
                     num(number_of(s, "success_rate")), num(bound(0)), num(bound(1)), count_of(s, "seed")));
  // what each sample drew besides its initial condition: the plant's model error
  const json draws = s.contains("draws") && s["draws"].is_array() ? s["draws"] : json::array();
  std::vector<std::string> drawn;
  for (const auto& d : draws) {
    if (!d.is_object()) continue;
    const bool normal = text_of(d, "distribution") == "normal";
    drawn.push_back(normal ? fmt::format("{} normal (mean {}, sd {})", esc(text_of(d, "name")), num(number_of(d, "mean")),
                                         num(number_of(d, "sd")))
                           : fmt::format("{} uniform on [{}, {}]", esc(text_of(d, "name")), num(number_of(d, "lo")),
                                         num(number_of(d, "hi"))));
  }
  if (!drawn.empty())
    b += p(fmt::format("Drawn per sample for the plant (the controller keeps the nominal values): {}.",
                       fmt::join(drawn, "; ")));
  std::vector<std::vector<std::string>> rows;
  const json outcomes = s.value("outcomes", json::object());
  for (const auto& [k, v] : outcomes.items())
    if (v.is_number() && v.get<long long>() > 0) rows.push_back({esc(k), std::to_string(v.get<long long>())});
  b += table({"outcome", "samples"}, rows);
  std::vector<std::vector<std::string>> stats;
  for (const char* k : {"settling_time", "control_effort", "max_abs_input", "final_norm"}) {
    const json st = s.value(k, json::object());
    if (!st.is_object() || st.empty()) continue;
    auto g = [&](const char* q) { return st.contains(q) && st[q].is_number() ? num(st[q].get<double>()) : "—"; };
    stats.push_back({esc(k), g("count"), g("min"), g("median"), g("mean"), g("p95"), g("max")});
  }
  if (!stats.empty()) b += table({"statistic", "runs", "min", "median", "mean", "95th percentile", "max"}, stats);
  b += fmt::format("<div class=\"sweep\" data-sweep=\"{}\"><div class=\"axes-choice\"></div>"
                   "<div class=\"plot scatter\"></div><div class=\"readout\"></div>"
                   "<div class=\"plot hist\" data-of=\"settling_time\"></div>"
                   "<div class=\"plot hist\" data-of=\"control_effort\"></div></div>",
                   id);
  const json failures = s.contains("failures") && s["failures"].is_array() ? s["failures"] : json::array();
  if (!failures.empty()) {
    b += fmt::format("<h3>Failures ({} in all; the first {} listed)</h3>", count_of(s, "failures_total"), failures.size());
    for (const auto& f : failures)
      b += fmt::format("<details class=\"failure\"><summary>sample {}: ({})</summary><p>{} at t = {}, |x| = {}</p></details>",
                       count_of(f, "index"), numbers_text(f, "initial_condition"), esc(text_of(f, "reason")),
                       num(number_of(f, "t_end")), num(number_of(f, "final_norm")));
  }
  return b;
}

json read_json(const fs::path& p) {
  std::ifstream f(p);
  if (!f) return nullptr;
  try {
    return json::parse(f);
  } catch (const json::exception&) {
    return nullptr;
  }
}

std::string page(const std::string& title, const std::string& nav, const std::string& body, const json& data) {
  const fs::path assets = report_assets_dir();
  const fs::path own = templates_dir() / "report";
  // < > & as \u escapes: no text of the spec can end the script element or
  // open a comment in it (JSON.parse reads them back)
  std::string blob;
  // text that is not UTF-8 (a CSV edited by hand) becomes U+FFFD, not an exception
  for (char ch : data.dump(-1, ' ', false, json::error_handler_t::replace)) {
    if (ch == '<') blob += "\\u003c";
    else if (ch == '>') blob += "\\u003e";
    else if (ch == '&') blob += "\\u0026";
    else blob += ch;
  }
  std::string o;
  o += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  o += "<meta name=\"generator\" content=\"nhgen\">\n";
  o += "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n";
  o += "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; script-src 'unsafe-inline'; "
       "style-src 'unsafe-inline'; img-src data:\">\n";
  o += "<title>" + esc(title) + "</title>\n";
  o += "<style>\n" + slurp(assets / "uPlot.min.css") + "\n" + slurp(own / "report.css") + "</style>\n</head>\n<body>\n";
  o += "<nav>" + nav + "</nav>\n<main>\n<h1>" + esc(title) + "</h1>\n" + body + "</main>\n";
  o += "<script type=\"application/json\" id=\"nhgen-data\">" + blob + "</script>\n";
  o += "<script>\n" + slurp(assets / "uPlot.iife.min.js") + "\n</script>\n";
  o += "<script>\n" + slurp(own / "report.js") + "</script>\n</body>\n</html>\n";
  return o;
}

std::string nav_link(const std::string& id, const std::string& text) {
  return fmt::format("<a href=\"#{}\">{}</a>", id, esc(text));
}

std::string slug(const std::string& s) {
  std::string o;
  for (char c : s) o += std::isalnum(static_cast<unsigned char>(c)) ? c : '-';
  return o;
}

}  // namespace

namespace {

// What the page collects from the methods' folders: their laws, runs,
// sweeps, the plots' data and the warnings worth reading.
struct MethodParts {
  json runs = json::array(), rows = json::array(), sweeps = json::array();
  std::vector<std::string> warnings;
  std::string laws, results, sweep_body;
};

void add_method(const Spec& sys, const MethodResults& m, bool only, MethodParts& parts) {
  json &runs = parts.runs, &rows = parts.rows, &sweeps = parts.sweeps;
  std::vector<std::string>& warnings = parts.warnings;
  std::string &laws = parts.laws, &results = parts.results, &sweep_body = parts.sweep_body;
  const std::string mid = slug(m.law.method);
  laws += fmt::format("<details class=\"law\"{}><summary>{}</summary>{}</details>\n", only ? " open" : "",
                      esc(m.law.method + ": " + m.law.title), law_body(sys, m.law));
  const json summary = read_json(m.folder / "summary.json");
  if (summary.is_object()) {
    const json rs = summary.contains("runs") && summary["runs"].is_array() ? summary["runs"] : json::array();
    for (size_t k = 0; k < rs.size(); ++k) {
      const std::string id = fmt::format("run-{}-{}", mid, k);
      const fs::path csv = m.folder / fmt::format("run_{}.csv", k);
      RunData d = run_data(sys, m.law, summary, rs[k], k, csv, id);
      const std::string x0 = numbers_text(rs[k], "initial_condition");
      results += fmt::format("<article class=\"run\" id=\"{}\"><h3>{}, initial condition {}: ({})</h3>{}"
                             "<p class=\"files\"><a href=\"{}run_{}.csv\">run_{}.csv</a> (every sample)</p>"
                             "<div class=\"plots\" data-run=\"{}\"></div></article>\n",
                             id, esc(m.law.method), k, x0, metrics_table(rs[k]), esc(m.link_prefix), k, k, runs.size());
      runs.push_back(d.plot);
      rows.push_back(d.row);
      warnings.insert(warnings.end(), d.warnings.begin(), d.warnings.end());
    }
  }
  const json sw = read_json(m.folder / "sweep.json");
  if (sw.is_object()) {
    const std::string id = "sweep-" + mid;
    sweep_body += fmt::format("<article id=\"{}\"><h3>{}</h3>{}</article>\n", id, esc(m.law.method),
                              sweep_html(sw, std::to_string(sweeps.size())));
    sweeps.push_back(sweep_data(sys, m.folder, id, m.law.method));
    if (count_of(sw, "runs_near_singular") > 0)
      warnings.push_back(fmt::format("sweep of {}: {} runs came within the singular threshold", m.law.method,
                                     count_of(sw, "runs_near_singular")));
    if (count_of(sw, "failures_total") > 0)
      warnings.push_back(fmt::format("sweep of {}: {} of {} samples failed", m.law.method,
                                     count_of(sw, "failures_total"), count_of(sw, "samples")));
  }
}

}  // namespace

std::string html_report(const ReportInput& in) {
  const Spec& sys = *in.sys;
  std::string body, nav = nav_link("system", "System");
  body += fmt::format("<p class=\"meta\">Spec {} · nhgen {}{}</p>\n", esc(in.spec_name), NHGEN_VERSION,
                      sys.title.empty() ? "" : " · " + esc(sys.title));
  body += system_section(sys, *in.analysis);
  if (in.analysis->chained) {
    body += chained_section(sys, *in.analysis->chained);
    nav += nav_link("chained", "Chained form");
  }
  json data = {{"system", sys.name}, {"state_names", sys.state_names}, {"input_names", sys.input_names},
               {"units", sys.report ? json(sys.report->units) : json::object()}};
  MethodParts parts;
  for (const auto& m : in.methods) add_method(sys, m, in.methods.size() == 1, parts);
  json &runs = parts.runs, &rows = parts.rows, &sweeps = parts.sweeps;
  std::vector<std::string>& warnings = parts.warnings;
  std::string &laws = parts.laws, &results = parts.results, &sweep_body = parts.sweep_body;
  if (!in.not_run.empty()) {
    std::string list = "<p>Methods that apply but refused this spec (not run):</p><ul class=\"not-run\">";
    for (const auto& [m, why] : in.not_run) list += "<li><b>" + esc(m) + "</b>: " + esc(why) + "</li>";
    laws += list + "</ul>";
  }
  if (!laws.empty()) {
    body += section("law", in.methods.size() == 1 ? "Control law" : "Control laws", laws);
    nav += nav_link("law", "Control law");
  }
  if (!warnings.empty()) {
    std::string w = "<ul class=\"warnings\">";
    for (const auto& s : warnings) w += "<li>" + esc(s) + "</li>";
    body += section("warnings", "Warnings worth reading", w + "</ul>");
    nav += nav_link("warnings", "Warnings");
  }
  if (rows.size() > 1) {
    body += section("comparison", "Comparison",
                    "<p>One row per method and initial condition; the best value of each column among the runs that "
                    "converged is marked; click a column to sort.</p><div id=\"comparison-table\"></div>");
    nav += nav_link("comparison", "Comparison");
  }
  if (!results.empty()) {
    body += section("runs", "Runs", results);
    nav += nav_link("runs", "Runs");
  }
  if (!sweep_body.empty()) {
    body += section("sweep", "Sweep", sweep_body);
    nav += nav_link("sweep", "Sweep");
  }
  data["runs"] = runs;
  data["comparison"] = rows;
  data["sweeps"] = sweeps;
  const std::string title = in.methods.empty() ? "nhgen analysis: " + sys.name : "nhgen report: " + sys.name;
  return page(title, nav, body, data);
}

}  // namespace nhgen
