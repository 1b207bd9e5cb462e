// The HTML report (docs/report.md): MathML typesetting against hand-written
// markup, the page's data against the CSV it was read from (decimation, mode
// changes, |x| computed here), the default plane rule, determinism, and the
// command line (run/sweep --method all, analyze --html). What a browser shows
// is tested in Chromium (tests/report/browser_test.sh).
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <vector>
#include <string_view>
#include <cstring>
#include <random>

#include "report/csv_cells.h"
#include "report/html_report.h"
#include "report/run_plots.h"
#include "report/thinned_csv.h"
#include "report/mathml.h"
#include "test_support.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace nhgen {
namespace {

TEST(MathML, NamesBecomeGreekLettersSubscriptsAndDots) {
  EXPECT_EQ(mathml_name("theta1"), "<msub><mi>θ</mi><mn>1</mn></msub>");
  EXPECT_EQ(mathml_name("x"), "<mi>x</mi>");
  EXPECT_EQ(mathml_name("Omega"), "<mi>Ω</mi>");
  EXPECT_EQ(mathml_name("x_dot"), "<mover><mi>x</mi><mo>.</mo></mover>");
  EXPECT_EQ(mathml_name("q_d2"), "<mover><mi>q</mi><mo>..</mo></mover>");
  EXPECT_EQ(mathml_name("q_d3"), "<msup><mi>q</mi><mrow><mo>(</mo><mn>3</mn><mo>)</mo></mrow></msup>");
  EXPECT_EQ(mathml_name("xi1_2"),
            "<msub><mi>ξ</mi><mrow><mn>1</mn><mo separator=\"true\">,</mo><mn>2</mn></mrow></msub>");
  EXPECT_EQ(mathml_name("u_max"), "<msub><mi>u</mi><mrow><mi>max</mi></mrow></msub>");
}

TEST(MathML, ProductsQuotientsPowersAndCalls) {
  EXPECT_EQ(mathml_text("2*x/3"),
            "<mrow><mfrac><mrow><mn>2</mn><mo>&#x2062;</mo><mi>x</mi></mrow><mrow><mn>3</mn></mrow></mfrac></mrow>");
  EXPECT_EQ(mathml_text("-sin(theta)^2 + 1"),
            "<mrow><mrow><mo>−</mo><msup><mrow><mi>sin</mi><mo>&#x2061;</mo><mrow><mo>(</mo><mi>θ</mi><mo>)</mo></mrow>"
            "</mrow><mrow><mn>2</mn></mrow></msup><mo>+</mo><mn>1</mn></mrow></mrow>");
  EXPECT_EQ(mathml_text("sqrt(x)"), "<mrow><msqrt><mi>x</mi></msqrt></mrow>");
  EXPECT_EQ(mathml_text("abs(y)"), "<mrow><mrow><mo>|</mo><mi>y</mi><mo>|</mo></mrow></mrow>");
  EXPECT_EQ(mathml_text("max2(a, b)"),
            "<mrow><mrow><mi>max</mi><mo>&#x2061;</mo><mrow><mo>(</mo><mi>a</mi><mo>,</mo><mi>b</mi><mo>)</mo></mrow></mrow></mrow>");
  // a sum as a factor keeps its parentheses; a word beside a factor gets a visible dot
  EXPECT_EQ(mathml_text("(x + 1)*y"),
            "<mrow><mrow><mrow><mo>(</mo><mrow><mi>x</mi><mo>+</mo><mn>1</mn></mrow><mo>)</mo></mrow><mo>&#x2062;</mo>"
            "<mi>y</mi></mrow></mrow>");
  EXPECT_EQ(mathml_text("c*dir"), "<mrow><mrow><mi>c</mi><mo>·</mo><mi>dir</mi></mrow></mrow>");
  // the spec syntax's unary plus, and a number after a factor gets a visible dot
  EXPECT_EQ(mathml_text("+x"), "<mrow><mi>x</mi></mrow>");
  EXPECT_EQ(mathml_text("a*+b"), "<mrow><mrow><mi>a</mi><mo>&#x2062;</mo><mi>b</mi></mrow></mrow>");
  EXPECT_EQ(mathml_text("x*2"), "<mrow><mrow><mi>x</mi><mo>·</mo><mn>2</mn></mrow></mrow>");
  EXPECT_EQ(mathml_text("x^-2"), "<mrow><msup><mi>x</mi><mrow><mrow><mo>−</mo><mn>2</mn></mrow></mrow></msup></mrow>");
}

TEST(MathML, NumbersInScientificNotation) {
  EXPECT_EQ(mathml_text("1e-06"), "<mrow><mrow><msup><mn>10</mn><mrow><mo>−</mo><mn>6</mn></mrow></msup></mrow></mrow>");
  EXPECT_EQ(mathml_text("2.5e+03"),
            "<mrow><mrow><mn>2.5</mn><mo>×</mo><msup><mn>10</mn><mrow><mn>3</mn></mrow></msup></mrow></mrow>");
}

TEST(MathML, TextItCannotReadIsShownEscaped) {
  EXPECT_EQ(mathml_text("x $ <y>"), "<ms>x $ &lt;y&gt;</ms>");
  EXPECT_EQ(mathml_text("sin(x"), "<ms>sin(x</ms>");
}

TEST(MathML, ExpressionsGoThroughThePrinter) {
  GiNaC::symbol th("theta"), l("l");
  // to_spec_string prints sin(theta)^2/l: a fraction with a power in its numerator
  EXPECT_EQ(mathml_expr(GiNaC::pow(GiNaC::sin(th), 2) / l),
            "<mrow><mfrac><mrow><msup><mrow><mi>sin</mi><mo>&#x2061;</mo><mrow><mo>(</mo><mi>θ</mi><mo>)</mo></mrow>"
            "</mrow><mrow><mn>2</mn></mrow></msup></mrow><mrow><mi>l</mi></mrow></mfrac></mrow>");
}

// The page's data blob.
json page_data(const std::string& html) {
  const std::string open = "<script type=\"application/json\" id=\"nhgen-data\">";
  const size_t a = html.find(open);
  EXPECT_NE(a, std::string::npos);
  const size_t b = html.find("</script>", a);
  std::string blob = html.substr(a + open.size(), b - a - open.size());
  for (size_t i = 0; (i = blob.find("<\\/", i)) != std::string::npos;) blob.replace(i, 3, "</");
  return json::parse(blob);
}

AnalysisReport analysis_of(const AnalysedSystem& a) {
  AnalysisReport r;
  r.larc = a.larc;
  r.chained = a.chained;
  return r;
}

TEST(Report, AnalysisAloneTypesetsEveryExpressionTheSameWayTwice) {
  for (const char* name : {"four_wheel_car", "brockett_3", "hopping_robot"}) {
    const AnalysedSystem a = analyse_system(test::example(name));
    const AnalysisReport r = analysis_of(a);
    ReportInput in;
    in.sys = &a.sys;
    in.analysis = &r;
    in.spec_name = std::string(name) + ".yaml";
    const std::string html = html_report(in);
    EXPECT_EQ(html, html_report(in)) << name;
    EXPECT_EQ(html.find("<ms>"), std::string::npos) << name << ": an expression the MathML reader could not read";
    EXPECT_NE(html.find("<math"), std::string::npos) << name;
    EXPECT_NE(html.find("LARC (controllability) <b>holds</b>"), std::string::npos) << name;
    EXPECT_NE(html.find("uPlot"), std::string::npos) << name << ": the plotting library is inlined";
    // nothing to fetch (uPlot's licence comment names its home page; the browser test watches the requests)
    for (const char* ref : {"src=\"http", "href=\"http", "url(http", "@import", "<link", "src=\"//"})
      EXPECT_EQ(html.find(ref), std::string::npos) << name << ": " << ref;
  }
}

// A run folder written here by hand: 5001 samples of a made-up trajectory with
// one mode change, so that every number the page shows can be derived here.
TEST(Report, RunDataIsTheCsvDecimatedWithEveryModeChangeKept) {
  AnalysedSystem a = analyse_system(test::example("four_wheel_car"));
  ControllerSpec c = a.sys.controller ? *a.sys.controller : ControllerSpec{};
  c.gains["plan"] = 0;  // the spec's pre-phase only: one monitor (rho), no pre_phase
  a.sys.controller = c;
  ControlLaw law = synthesize_law(a, "sigma-process");
  ASSERT_EQ(law.monitors.size(), 1u);  // rho
  const fs::path dir = fs::temp_directory_path() / fmt::format("nhgen_report_test_{}", ::getpid());
  fs::remove_all(dir);
  fs::create_directories(dir);
  const int rows = 5001, change = 2345;
  std::ofstream csv(dir / "run_0.csv");
  csv << "t,x,y,theta,phi,z1,z2,z3,z4,u1,u2,rho,mode\n";
  auto state = [](int i, int j) { return std::cos(0.001 * i * (j + 1)) * std::exp(-0.0005 * i) * (j + 1); };
  for (int i = 0; i < rows; ++i) {
    csv << fmt::format("{:.10g}", i * 0.004);
    for (int j = 0; j < 4; ++j) csv << fmt::format(",{:.10g}", state(i, j));
    for (int j = 0; j < 4; ++j) csv << ",0";
    csv << ",1,-1,0.5," << (i < change ? 0 : 1) << "\n";
  }
  csv.close();
  json summary = {{"mode_names", {"open-loop", "sigma", "hold"}},
                  {"success_radius", 0.01},
                  {"runs", {{{"initial_condition", {1, 2, 3, 4}}, {"converged", true}, {"reason", nullptr},
                             {"final_norm", 0.5}, {"settling_time", 3.0}, {"control_effort", 7.0},
                             {"max_abs_input", 1.0}, {"chattering", 2.0}, {"t_end", 20.0}, {"events", json::array()}}}}};
  std::ofstream(dir / "summary.json") << summary.dump();
  const AnalysisReport r = analysis_of(a);
  ReportInput in;
  in.sys = &a.sys;
  in.analysis = &r;
  in.methods.push_back({law, dir, ""});
  const json d = page_data(html_report(in));
  fs::remove_all(dir);
  ASSERT_EQ(d["runs"].size(), 1u);
  const json& run = d["runs"][0];
  const auto& t = run["t"];
  // stride ceil(5001 / 1500) = 4: rows 0, 4, ..., 5000 (1251), plus the mode change at 2345
  ASSERT_EQ(t.size(), 1252u);
  EXPECT_DOUBLE_EQ(t[0].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(t.back().get<double>(), 20.0);
  EXPECT_EQ(run["modes"], json::parse(R"([{"t": 0, "name": "open-loop"}, {"t": 9.38, "name": "sigma"}])"));
  EXPECT_EQ(run["states"]["names"], json::parse(R"(["x", "y", "theta", "phi"])"));
  EXPECT_EQ(run["chained"]["names"], json::parse(R"(["z1", "z2", "z3", "z4"])"));
  EXPECT_EQ(run["inputs"]["names"], json::parse(R"(["u1", "u2"])"));
  EXPECT_EQ(run["monitors"]["names"], json::parse(R"(["rho"])"));
  EXPECT_EQ(run["plane"], json::parse("[0, 1, 2]"));  // x, y and the heading theta
  // every shown value is the CSV's to 6 digits, and |x| (the target is the origin) is computed here
  size_t k = 0;
  for (int i = 0; i < rows; ++i) {
    if (!(i % 4 == 0 || i == change || i == rows - 1)) continue;
    double norm = 0;
    for (int j = 0; j < 4; ++j) {
      const double v = std::stod(fmt::format("{:.10g}", state(i, j)));
      EXPECT_NEAR(run["states"]["series"][j][k].get<double>(), v, 1e-5 * std::abs(v) + 1e-300) << i;
      norm += v * v;
    }
    EXPECT_NEAR(run["norm"][k].get<double>(), std::sqrt(norm), 1e-5 * std::sqrt(norm)) << i;
    ++k;
  }
  EXPECT_EQ(k, t.size());
  ASSERT_EQ(d["comparison"].size(), 1u);
  EXPECT_EQ(d["comparison"][0]["settling_time"], 3.0);
  EXPECT_EQ(d["comparison"][0]["method"], "sigma-process");
}

TEST(Report, DefaultPlaneIsXYWithTheHeadingAndYawForEulerAngles) {
  auto plane_of = [](const std::string& yaml) {
    const AnalysedSystem a = test::analyse_text(yaml);
    ControlLaw law;  // no runs: the plane shows in a run's data only, so fake one run folder
    const fs::path dir = fs::temp_directory_path() / fmt::format("nhgen_plane_{}", ::getpid());
    fs::remove_all(dir);
    fs::create_directories(dir);
    std::ofstream(dir / "summary.json") << R"({"runs": [{"converged": true}]})";
    std::string head = "t";
    for (const auto& n : a.sys.state_names) head += "," + n;
    for (const auto& n : a.sys.input_names) head += "," + n;
    std::ofstream(dir / "run_0.csv") << head << ",mode\n";
    const AnalysisReport r = analysis_of(a);
    ReportInput in;
    in.sys = &a.sys;
    in.analysis = &r;
    in.methods.push_back({law, dir, ""});
    const json d = page_data(html_report(in));
    fs::remove_all(dir);
    return d["runs"][0]["plane"];
  };
  const std::string euler = R"(name: euler
states: [x, y, z, phi, theta, psi]
inputs: [u1, u2, u3, u4]
dynamics: {x: u1, y: u2, z: u3, phi: u4, theta: 0, psi: 0}
)";
  EXPECT_EQ(plane_of(euler), json::parse("[0, 1, 5]"));
  const std::string trailer = R"(name: trailer
states: [x, y, theta0, theta1]
inputs: [v, w]
dynamics: {x: cos(theta0)*v, y: sin(theta0)*v, theta0: w, theta1: sin(theta0 - theta1)*v}
)";
  EXPECT_EQ(plane_of(trailer), json::parse("[0, 1, 2]"));
  const std::string chained = R"(name: chained3
states: [x1, x2, x3]
inputs: [u1, u2]
dynamics: {x1: u1, x2: u2, x3: x2*u1}
)";
  EXPECT_EQ(plane_of(chained), json::array());
  EXPECT_EQ(plane_of(chained + "report: {plane: [x3, x1]}\n"), json::parse("[2, 0]"));
}

// What the simulator may write and the page must survive: a state named like a
// column of sweep_samples.csv, NaN written as null in sweep.json, a subnormal
// value, a non-finite mode, a CSV with too few columns, spec text that would
// end the page's script element.
TEST(Report, SurvivesOddNamesNullsSubnormalsAndShortCsvs) {
  const std::string yaml = R"(name: odd
title: "</script><script>alert(1)</script> & co"
states: [outcome, y, theta]
inputs: [u1, u2]
dynamics: {outcome: cos(theta)*u1, y: sin(theta)*u1, theta: u2}
report:
  units: {outcome: "<!--<script>", t: "s & more"}
)";
  const AnalysedSystem a = test::analyse_text(yaml);
  const fs::path dir = fs::temp_directory_path() / fmt::format("nhgen_report_odd_{}", ::getpid());
  fs::remove_all(dir);
  fs::create_directories(dir / "m1");
  fs::create_directories(dir / "m2");
  std::ofstream(dir / "m1" / "summary.json")
      << R"({"mode_names": ["only"], "success_radius": null,
            "runs": [{"converged": false, "reason": "nonfinite_state", "final_norm": null, "t_end": null,
                      "initial_condition": [1, null, 0], "events": [{"kind": "nonfinite_state", "t": null}]}]})";
  std::ofstream(dir / "m1" / "run_0.csv") << "t,outcome,y,theta,u1,u2,mode\n0,1,2,3,4,5,0\n0.1,1e-310,nan,inf,1,1,nan\n";
  std::ofstream(dir / "m2" / "summary.json") << R"({"runs": [{"converged": true}]})";
  std::ofstream(dir / "m2" / "run_0.csv") << "t,outcome\n0,1\n";  // too few columns
  std::ofstream(dir / "m1" / "sweep.json")
      << R"({"samples": 3, "successes": 1, "success_rate": null, "ci95": [null, 0.9], "outcomes": {"converged": 1},
            "failures_total": 2, "failures": [{"index": 1, "initial_condition": [0.1, null, 0.3], "final_norm": null,
                                                "t_end": 0.5, "reason": "nonfinite_state"}]})";
  std::ofstream(dir / "m1" / "sweep_samples.csv")
      << "index,outcome,y,theta,outcome,settling_time,control_effort,max_abs_input,final_norm,t_end,chattering,"
         "time_near_singular,steps\n"
         "0,0.1,0.2,0.3,converged,1.5,2,3,1e-7,10,0.5,0,10000\n1,0.1,0.2,0.3,nonfinite_state,,nan,nan,nan,0.5,0,0,500\n"
         "2,-0.1,0.2,0.3,left_domain,,1,1,2,0.7,1,0,700\n";
  const AnalysisReport r = analysis_of(a);
  ReportInput in;
  in.sys = &a.sys;
  in.analysis = &r;
  ControlLaw law;
  law.method = "m1";
  in.methods.push_back({law, dir / "m1", "m1/"});
  law.method = "m2";
  in.methods.push_back({law, dir / "m2", "m2/"});
  std::string html;
  ASSERT_NO_THROW(html = html_report(in));
  fs::remove_all(dir);
  // three script elements: the data, uPlot, report.js; the title escaped, never a live tag
  size_t scripts = 0;
  for (size_t i = 0; (i = html.find("<script", i)) != std::string::npos; ++i) ++scripts;
  EXPECT_EQ(scripts, 3u);
  EXPECT_NE(html.find("&lt;/script&gt;&lt;script&gt;alert(1)"), std::string::npos);
  const json d = page_data(html);
  EXPECT_EQ(d["units"]["outcome"], "<!--<script>");
  ASSERT_EQ(d["runs"].size(), 2u);
  EXPECT_EQ(d["runs"][0]["states"]["series"][0][1], 0.0);  // 1e-310 shown as 0
  EXPECT_TRUE(d["runs"][0]["states"]["series"][1][1].is_null());  // nan
  EXPECT_EQ(d["runs"][0]["modes"].size(), 1u);  // the NaN mode is no mode change
  EXPECT_FALSE(d["runs"][1].contains("t"));  // too few columns: no plot data, a warning
  EXPECT_NE(html.find("run_0.csv is missing or has too few columns"), std::string::npos);
  // the state called outcome is a state: read by position
  ASSERT_EQ(d["sweeps"].size(), 1u);
  const json& sw = d["sweeps"][0];
  EXPECT_EQ(sw["x0"][0], json::parse("[0.1, 0.1, -0.1]"));
  EXPECT_EQ(sw["outcomes"], json::parse(R"(["converged", "nonfinite_state", "left_domain"])"));
  EXPECT_EQ(sw["outcome"], json::parse("[0, 1, 2]"));
  EXPECT_EQ(sw["settling_time"][0], 1.5);
  EXPECT_TRUE(sw["settling_time"][1].is_null());
}

// ---- the command line ----------------------------------------------------------------

TEST(ReportCli, RunAllWritesOneFolderPerMethodAndComparesThem) {
  const fs::path dir = fs::temp_directory_path() / fmt::format("nhgen_report_all_{}", ::getpid());
  fs::remove_all(dir);
  const std::string spec = test::source_path("tests/report/unicycle_wheel.yaml");
  const auto r = test::run_nhgen(fmt::format("run '{}' --method all --out '{}' --quiet", spec, dir.string()));
  ASSERT_EQ(r.status, 0) << r.err;
  std::ifstream f(dir / "summary.json");
  const json s = json::parse(f);
  // the methods that apply (nhgen synthesize --method list): sigma-process, puol, ls-steering,
  // mccloskey-murray and the two thesis methods for a first-order chained form
  std::vector<std::string> methods = s["methods"];
  EXPECT_GE(methods.size(), 4u);
  EXPECT_NE(std::find(methods.begin(), methods.end(), "sigma-process"), methods.end());
  EXPECT_NE(std::find(methods.begin(), methods.end(), "ls-steering"), methods.end());
  ASSERT_EQ(s["runs"].size(), 2 * methods.size());
  for (const auto& run : s["runs"]) {
    const std::string m = run["method"];
    EXPECT_TRUE(fs::exists(dir / m / "summary.json")) << m;
    EXPECT_TRUE(fs::exists(dir / m / fmt::format("run_{}.csv", run["initial_condition_index"].get<int>()))) << m;
    EXPECT_TRUE(fs::exists(dir / m / "law.txt")) << m;
  }
  std::ifstream h(dir / "report.html");
  std::stringstream html;
  html << h.rdbuf();
  const json d = page_data(html.str());
  EXPECT_EQ(d["comparison"].size(), s["runs"].size());
  EXPECT_EQ(d["runs"].size(), s["runs"].size());
  // the same folder again: replaced as a whole (the method folders are nhgen's)
  const auto again = test::run_nhgen(fmt::format("run '{}' --method all --out '{}' --quiet", spec, dir.string()));
  EXPECT_EQ(again.status, 0) << again.err;
  // a sweep of every method into it keeps the runs and adds sweep_samples.csv
  const auto sw = test::run_nhgen(fmt::format("sweep '{}' --method all --samples 20 --out '{}' --quiet", spec, dir.string()));
  ASSERT_EQ(sw.status, 0) << sw.err;
  for (const auto& m : methods) {
    EXPECT_TRUE(fs::exists(dir / m / "summary.json")) << m;
    std::ifstream samples(dir / m / "sweep_samples.csv");
    std::string line;
    int lines = 0;
    while (std::getline(samples, line)) ++lines;
    EXPECT_EQ(lines, 21) << m;  // header + one row per sample
  }
  fs::remove_all(dir);
}

// A spec whose gains belong to its own method: under --method all the methods
// that do not know them refuse, are listed as not run (summary.json, the page)
// and the others run.
TEST(ReportCli, MethodsThatRefuseTheSpecAreListedNotRun) {
  const fs::path dir = fs::temp_directory_path() / fmt::format("nhgen_report_notrun_{}", ::getpid());
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path spec = dir / "car_trailer_gains.yaml";
  {
    std::ifstream in(test::example("car_trailer"));
    std::stringstream text;
    text << in.rdbuf();
    std::string t = text.str();
    const std::string method = "  method: sigma-process\n";
    ASSERT_NE(t.find(method), std::string::npos);
    t.replace(t.find(method), method.size(), method + "  gains: {pre_dir: 1, m_pre: 20, c_min: 10, kappa: 0}\n");
    std::ofstream(spec) << t;
  }
  const auto r = test::run_nhgen(fmt::format("run '{}' --method all --out '{}' --quiet", spec.string(),
                                             (dir / "out").string()));
  ASSERT_EQ(r.status, 0) << r.err;
  std::ifstream f(dir / "out" / "summary.json");
  const json s = json::parse(f);
  // the spec's gains (pre_dir, m_pre, c_min, kappa) are the sigma-process's: puol knows none of them
  EXPECT_EQ(s["methods"][0], "sigma-process");
  bool puol_refused = false;
  for (const auto& n : s["not_run"])
    if (n["method"] == "puol") puol_refused = n["reason"].get<std::string>().find("has no gain") != std::string::npos;
  EXPECT_TRUE(puol_refused) << s["not_run"].dump();
  std::ifstream h(dir / "out" / "report.html");
  std::stringstream html;
  html << h.rdbuf();
  EXPECT_NE(html.str().find("<li><b>puol</b>: "), std::string::npos);
  fs::remove_all(dir);
}

TEST(ReportCli, SweepSamplesAreTheSweepsOwnNumbers) {
  const fs::path dir = fs::temp_directory_path() / fmt::format("nhgen_report_sw_{}", ::getpid());
  fs::remove_all(dir);
  const auto r = test::run_nhgen(fmt::format("sweep '{}' --samples 40 --out '{}' --quiet",
                                             test::source_path("tests/report/unicycle_wheel.yaml"), dir.string()));
  ASSERT_EQ(r.status, 0) << r.err;
  std::ifstream f(dir / "sweep.json");
  const json s = json::parse(f);
  std::ifstream c(dir / "sweep_samples.csv");
  std::string line;
  std::getline(c, line);
  EXPECT_EQ(line,
            "index,x,y,theta,outcome,settling_time,control_effort,max_abs_input,final_norm,t_end,chattering,"
            "time_near_singular,steps");
  long long converged = 0, n = 0;
  const std::vector<double> lo = s["box"]["lo"], hi = s["box"]["hi"];
  while (std::getline(c, line)) {
    std::stringstream ls(line);
    std::string cell;
    std::vector<std::string> cells;
    while (std::getline(ls, cell, ',')) cells.push_back(cell);
    ASSERT_GE(cells.size(), 5u);
    EXPECT_EQ(std::stoll(cells[0]), n);
    for (size_t j = 0; j < 3; ++j) {  // inside the box
      const double v = std::stod(cells[1 + j]);
      EXPECT_GE(v, lo[j]);
      EXPECT_LE(v, hi[j]);
    }
    converged += cells[4] == "converged";
    ++n;
  }
  EXPECT_EQ(n, 40);
  EXPECT_EQ(converged, s["successes"].get<long long>());
  // and the failures sweep.json lists are the rows that did not converge
  for (const auto& fl : s["failures"]) EXPECT_LT(fl["index"].get<long long>(), n);
  fs::remove_all(dir);
}

TEST(ReportCli, AnalyzeHtmlWritesThePageAndRefusesAFolder) {
  const fs::path dir = fs::temp_directory_path() / fmt::format("nhgen_report_an_{}", ::getpid());
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string car = test::example("four_wheel_car");
  const auto r = test::run_nhgen(fmt::format("analyze '{}' --html '{}'", car, (dir / "a.html").string()));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("LARC"), std::string::npos);  // the text report still goes to stdout
  EXPECT_TRUE(fs::exists(dir / "a.html"));
  const auto bad = test::run_nhgen(fmt::format("analyze '{}' --html '{}'", car, dir.string()));
  EXPECT_EQ(bad.status, 2) << bad.err;
  const auto missing = test::run_nhgen(fmt::format("analyze '{}' --html '{}'", car, (dir / "no" / "a.html").string()));
  EXPECT_EQ(missing.status, 2) << missing.err;
  size_t files = 0;
  for (const auto& e : fs::directory_iterator(dir)) files += e.is_regular_file();
  EXPECT_EQ(files, 1u) << "no temporary file left beside the page";
  fs::remove_all(dir);
}

TEST(ReportCli, FoldersAndFilesThatAreNotNhgensAreRefused) {
  const fs::path dir = fs::temp_directory_path() / fmt::format("nhgen_report_refuse_{}", ::getpid());
  fs::remove_all(dir);
  const std::string car = test::example("four_wheel_car");
  // a user's report.html in the output folder
  fs::create_directories(dir / "out");
  std::ofstream(dir / "out" / "report.html") << "<!DOCTYPE html><p>my notes</p>";
  auto r = test::run_nhgen(fmt::format("run '{}' --out '{}' --quiet", car, (dir / "out").string()));
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("report.html"), std::string::npos) << r.err;
  // a folder named after a method that holds no results of nhgen's
  fs::remove(dir / "out" / "report.html");
  fs::create_directories(dir / "out" / "sigma-process");
  std::ofstream(dir / "out" / "sigma-process" / "law.txt") << "my law";
  r = test::run_nhgen(fmt::format("run '{}' --out '{}' --quiet", car, (dir / "out").string()));
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_TRUE(fs::exists(dir / "out" / "sigma-process" / "law.txt"));
  // analyze --html over a file that is not a page of nhgen's, e.g. the spec itself
  fs::copy_file(car, dir / "car.yaml");
  r = test::run_nhgen(fmt::format("analyze '{}' --html '{}'", (dir / "car.yaml").string(), (dir / "car.yaml").string()));
  EXPECT_EQ(r.status, 2) << r.err;
  std::ifstream spec(dir / "car.yaml");
  std::string first;
  std::getline(spec, first);
  EXPECT_EQ(first.rfind("#", 0), 0u) << "the spec is untouched";
  // and over its own page again: replaced
  r = test::run_nhgen(fmt::format("analyze '{}' --html '{}'", car, (dir / "a.html").string()));
  ASSERT_EQ(r.status, 0) << r.err;
  r = test::run_nhgen(fmt::format("analyze '{}' --html '{}'", car, (dir / "a.html").string()));
  EXPECT_EQ(r.status, 0) << r.err;
  fs::remove_all(dir);
}

TEST(ReportCli, GenerateRefusesMethodAll) {
  const auto r = test::run_nhgen(fmt::format("generate '{}' --method all --out /tmp/nhgen_never_written",
                                             test::example("four_wheel_car")));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--method"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists("/tmp/nhgen_never_written"));
}

// The CSV cells are read as strtod reads them (from_chars, strtod where it refuses).
TEST(ReportCsv, CellsReadAsStrtodReadsThem) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> mant(-1, 1), expo(-320, 308);
  std::vector<std::string> cells = {"0", "-0", "nan", "-nan", "inf", "-inf", "1e-320", "1.5e308", "2e400",
                                    "0.1", "  3", "3 ", "abc", "", "1,5", "0x10", "+2", "1e", "."};
  char buf[64];
  for (int k = 0; k < 5000; ++k) {
    const double v = mant(rng) * std::pow(10.0, expo(rng));
    std::snprintf(buf, sizeof buf, k % 2 ? "%.10g" : "%.17g", v);
    cells.push_back(buf);
  }
  for (const std::string& c : cells) {
    const double want = std::strtod(c.c_str(), nullptr), got = cell_number(c);
    if (std::isnan(want)) EXPECT_TRUE(std::isnan(got)) << "'" << c << "'";
    else EXPECT_EQ(std::memcmp(&want, &got, sizeof want), 0) << "'" << c << "': " << got << " vs " << want;
  }
  std::vector<std::string_view> v;
  split_cells("a,,b,", v);
  EXPECT_EQ(v, (std::vector<std::string_view>{"a", "", "b", ""}));
  split_cells("", v);
  EXPECT_EQ(v, (std::vector<std::string_view>{""}));
}

// The plots read every row's last cell but parse only the rows they keep: the
// rows, values and mode changes below are worked out by hand from the text.
TEST(ReportCsv, ThinnedReadKeepsTheRowsTheRuleNamesWithTheirCells) {
  const fs::path path = fs::temp_directory_path() / fmt::format("nhgen_thinned_{}.csv", ::getpid());
  // an empty cell, a short row, an empty line, no newline at the end
  std::ofstream(path) << "t,a,mode\n0,1.5,0\n0.1,2,0\n0.2,,1\n0.3,4,1\n0.4\n\n0.6,7,1\n0.7,8,1";
  std::vector<size_t> seen_n;
  const ThinnedCsv c = read_thinned_csv(path, [&](size_t i, size_t n, bool changed) {
    seen_n.push_back(n);
    return i % 3 == 0 || changed || i + 1 == n;
  });
  fs::remove(path);
  EXPECT_EQ(c.head, (std::vector<std::string>{"t", "a", "mode"}));
  EXPECT_EQ(c.rows, 8u);
  EXPECT_EQ(seen_n, std::vector<size_t>(8, 8u));  // every row asked about, knowing how many there are
  // row 1 (same mode, 1 % 3 != 0) is left out; rows 4 and 5 have no mode (NaN): a change each, as is row 6 after them
  EXPECT_EQ(c.kept, (std::vector<size_t>{0, 2, 3, 4, 5, 6, 7}));
  EXPECT_EQ(c.changed, (std::vector<char>{1, 1, 0, 1, 1, 1, 0}));
  const auto same = [](const std::vector<double>& got, const std::vector<double>& want) {
    if (got.size() != want.size()) return false;
    for (size_t k = 0; k < got.size(); ++k)
      if (!(got[k] == want[k] || (std::isnan(got[k]) && std::isnan(want[k])))) return false;
    return true;
  };
  ASSERT_EQ(c.cols.size(), 3u);
  EXPECT_TRUE(same(c.cols[0], {0, 0.2, 0.3, 0.4, NAN, 0.6, 0.7}));
  EXPECT_TRUE(same(c.cols[1], {1.5, NAN, 4, NAN, NAN, 7, 8}));
  EXPECT_TRUE(same(c.cols[2], {0, 1, 1, NAN, NAN, 1, 1}));
  // nothing to read: no header, no rows
  const ThinnedCsv none = read_thinned_csv(path, [](size_t, size_t, bool) { return true; });
  EXPECT_TRUE(none.head.empty());
  EXPECT_EQ(none.rows, 0u);
}

// The SVG plots the distance to simulation.target, as the report does: |x - target|
// runs from 1 down to 1e-5 here, where |x| would stay near |target| = 2.
TEST(ReportCsv, RunPlotNormIsTheDistanceToTheTarget) {
  const AnalysedSystem a = test::analyse_text(R"(name: to_target
states: [x, y, theta]
inputs: [v, w]
dynamics: {x: cos(theta)*v, y: sin(theta)*v, theta: w}
simulation: {target: {x: 2, y: 0, theta: 0}, initial_conditions: [[3, 0, 0]]}
)");
  const fs::path csv = fs::temp_directory_path() / fmt::format("nhgen_plot_{}.csv", ::getpid());
  const fs::path svg = csv.string() + ".svg";
  std::ofstream(csv) << "t,x,y,theta,v,w,mode\n0,3,0,0,1,0,0\n1,2.00001,0,0,0,0,0\n";
  ASSERT_TRUE(write_run_plot(csv.string(), svg.string(), a.sys, 1e-3));
  std::ifstream in(svg);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  fs::remove(csv);
  fs::remove(svg);
  EXPECT_NE(text.find(">|x - target|<"), std::string::npos);
  EXPECT_NE(text.find("text-anchor='end'>1e0<"), std::string::npos);   // the top of the log panel: |x - target| = 1
  EXPECT_NE(text.find("text-anchor='end'>1e-5<"), std::string::npos);  // its bottom, under the radius 1e-3
}

}  // namespace
}  // namespace nhgen
