// Tests of the runtime on hand-written models in the generated-code shape
// (tests/runtime/): the headers emitted code includes (runtime/nhgen: integrators,
// checks and metrics, the CompiledModel interface), the adaptive integrator
// (runtime/nhgen_odeint), and the simulator application library
// (runtime/simulator: CSV / JSON output, statistics, the sweep, the command
// line), and the template.
#include <gtest/gtest.h>

#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "nhgen/dense_solve.hpp"
#include "nhgen/math.hpp"
#include "nhgen/model.hpp"
#include "nhgen/options.hpp"
#include "nhgen/result.hpp"
#include "nhgen/rk4.hpp"
#include "nhgen/simulate.hpp"
#include "nhgen/simulator.hpp"
#include "nhgen_odeint/adaptive.hpp"
#include "nhgen_sim/atomic_file.hpp"
#include "nhgen_sim/csv.hpp"
#include "nhgen_sim/json.hpp"
#include "nhgen_sim/stats.hpp"
#include "nhgen_sim/summary.hpp"
#include "nhgen_sim/sweep.hpp"
#include "runtime/car4_model.hpp"
#include "runtime/sigma3_model.hpp"
#include "runtime/test_models.hpp"
#include "runtime/unicycle_model.hpp"

// Required (CMakeLists.txt: a configure error without it), so that the template
// golden tests below always build and run.
#include <kainjow/mustache.hpp>

// The checked-in rendering of templates/sim_main.cpp.mustache for sigma3, compiled
// here under another name so the test proves the rendered template builds and runs.
#define main nhgen_rendered_sim_main
#include "runtime/sim_main_sigma3.cpp"
#undef main

// Counts heap allocations, to check that the simulation loop makes none.
static std::atomic<long long> g_allocations{0};
void* operator new(std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace fs = std::filesystem;
using nhgen::EventKind;
using nhgen::RunResult;
using nhgen::SimOptions;
using Sigma3 = nhgen_gen::sigma3::model;
using Unicycle = nhgen_gen::unicycle::model;
using Car4 = nhgen_gen::car4::model;

namespace {

const fs::path kSourceDir = fs::path(__FILE__).parent_path().parent_path();

// ---------------------------------------------------------------- a tiny JSON reader
// Enough to prove the writer's output is valid JSON and read values back.
struct Json {
  enum Type { null, boolean, number, string, array, object } type = null;
  bool b = false;
  double n = 0;
  std::string s;
  std::vector<Json> a;
  std::vector<std::pair<std::string, Json>> o;

  bool has(const std::string& k) const {
    for (const auto& kv : o)
      if (kv.first == k) return true;
    return false;
  }
  const Json& operator[](const std::string& k) const {
    for (const auto& kv : o)
      if (kv.first == k) return kv.second;
    throw std::runtime_error("no key " + k);
  }
  const Json& operator[](std::size_t i) const { return a.at(i); }
};

class JsonReader {
 public:
  explicit JsonReader(const std::string& text) : t_(text) {}
  Json parse() {
    Json v = value();
    ws();
    if (i_ != t_.size()) fail("trailing text");
    return v;
  }

 private:
  [[noreturn]] void fail(const std::string& why) {
    throw std::runtime_error("JSON: " + why + " at offset " + std::to_string(i_));
  }
  void ws() {
    while (i_ < t_.size() && (t_[i_] == ' ' || t_[i_] == '\n' || t_[i_] == '\t' || t_[i_] == '\r')) ++i_;
  }
  bool lit(const char* w) {
    const std::size_t n = std::char_traits<char>::length(w);
    if (t_.compare(i_, n, w) != 0) return false;
    i_ += n;
    return true;
  }
  std::string str() {
    if (t_[i_] != '"') fail("expected string");
    ++i_;
    std::string r;
    for (;;) {
      if (i_ >= t_.size()) fail("unterminated string");
      const char c = t_[i_++];
      if (c == '"') return r;
      if (static_cast<unsigned char>(c) < 0x20) fail("raw control character in string");
      if (c != '\\') {
        r += c;
        continue;
      }
      const char e = t_[i_++];
      switch (e) {
        case '"': r += '"'; break;
        case '\\': r += '\\'; break;
        case '/': r += '/'; break;
        case 'b': r += '\b'; break;
        case 'f': r += '\f'; break;
        case 'n': r += '\n'; break;
        case 'r': r += '\r'; break;
        case 't': r += '\t'; break;
        case 'u': {
          const unsigned v = std::stoul(t_.substr(i_, 4), nullptr, 16);
          i_ += 4;
          if (v >= 0x80) fail("only \\u00XX expected");
          r += static_cast<char>(v);
          break;
        }
        default: fail("bad escape");
      }
    }
  }
  Json value() {
    ws();
    if (i_ >= t_.size()) fail("unexpected end");
    Json v;
    const char c = t_[i_];
    if (c == '{') {
      v.type = Json::object;
      ++i_;
      ws();
      if (t_[i_] == '}') return ++i_, v;
      for (;;) {
        ws();
        std::string k = str();
        ws();
        if (t_[i_++] != ':') fail("expected ':'");
        v.o.emplace_back(k, value());
        ws();
        if (t_[i_] == ',') { ++i_; continue; }
        if (t_[i_] == '}') return ++i_, v;
        fail("expected ',' or '}'");
      }
    }
    if (c == '[') {
      v.type = Json::array;
      ++i_;
      ws();
      if (t_[i_] == ']') return ++i_, v;
      for (;;) {
        v.a.push_back(value());
        ws();
        if (t_[i_] == ',') { ++i_; continue; }
        if (t_[i_] == ']') return ++i_, v;
        fail("expected ',' or ']'");
      }
    }
    if (c == '"') {
      v.type = Json::string;
      v.s = str();
      return v;
    }
    if (lit("true")) { v.type = Json::boolean; v.b = true; return v; }
    if (lit("false")) { v.type = Json::boolean; return v; }
    if (lit("null")) return v;
    // number: JSON grammar -?(0|[1-9][0-9]*)(.[0-9]+)?([eE][+-]?[0-9]+)?
    const std::size_t start = i_;
    if (t_[i_] == '-') ++i_;
    if (i_ >= t_.size() || !std::isdigit(static_cast<unsigned char>(t_[i_]))) fail("bad value");
    if (t_[i_] == '0') ++i_; else while (i_ < t_.size() && std::isdigit(static_cast<unsigned char>(t_[i_]))) ++i_;
    if (i_ < t_.size() && t_[i_] == '.') {
      ++i_;
      if (!std::isdigit(static_cast<unsigned char>(t_[i_]))) fail("bad fraction");
      while (i_ < t_.size() && std::isdigit(static_cast<unsigned char>(t_[i_]))) ++i_;
    }
    if (i_ < t_.size() && (t_[i_] == 'e' || t_[i_] == 'E')) {
      ++i_;
      if (t_[i_] == '+' || t_[i_] == '-') ++i_;
      if (!std::isdigit(static_cast<unsigned char>(t_[i_]))) fail("bad exponent");
      while (i_ < t_.size() && std::isdigit(static_cast<unsigned char>(t_[i_]))) ++i_;
    }
    v.type = Json::number;
    v.n = std::stod(t_.substr(start, i_ - start));
    return v;
  }

  const std::string& t_;
  std::size_t i_ = 0;
};

Json parse_json(const std::string& text) { return JsonReader(text).parse(); }

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<std::string> read_lines(const fs::path& p) {
  std::ifstream in(p);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  return lines;
}

// A fresh directory under the system temp folder, removed at the end of the test.
struct TempDir {
  fs::path path;
  TempDir() {
    std::string tmpl = (fs::temp_directory_path() / "nhgen_runtime_XXXXXX").string();
    if (!mkdtemp(tmpl.data())) throw std::runtime_error("mkdtemp failed");
    path = tmpl;
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

// A captured FILE* (tmpfile) read back as text.
std::string slurp(std::FILE* f) {
  std::fflush(f);
  std::rewind(f);
  std::string s;
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, f)) > 0;) s.append(buf, n);
  return s;
}

// simulate<Model> (RK4) or simulate_adaptive<Model>, by opt.integrator, as a CompiledModel does.
template <class Model>
RunResult simulate_any(const typename nhgen::model_traits<Model>::state& x0, const SimOptions& opt) {
  return opt.integrator == nhgen::Integrator::adaptive ? nhgen::simulate_adaptive<Model>(x0, opt)
                                                       : nhgen::simulate<Model>(x0, opt);
}

int run_sim(std::vector<std::string> args) {
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  nhgen::SimConfig cfg;
  cfg.initial_conditions = {{1, 1, 1}, {0.5, -0.5, 0.2}};
  cfg.sweep_lo = {0.2, -1, -1};
  cfg.sweep_hi = {1.5, 1, 1};
  cfg.seed = 7;
  cfg.samples = 20;
  return nhgen::sim_main(static_cast<int>(args.size()), argv.data(),
                         nhgen::compiled_model<Sigma3>(&nhgen::simulate_adaptive_from<Sigma3>), cfg);
}

}  // namespace

// ---------------------------------------------------------------- math.hpp
TEST(RuntimeMath, SgnSatMinMax) {
  EXPECT_EQ(nhgen::sgn(0.0), 0.0);
  EXPECT_EQ(nhgen::sgn(-0.0), 0.0);
  EXPECT_EQ(nhgen::sgn(3.5), 1.0);
  EXPECT_EQ(nhgen::sgn(-1e-300), -1.0);
  EXPECT_EQ(nhgen::sat(0.25), 0.25);
  EXPECT_EQ(nhgen::sat(7.0), 1.0);
  EXPECT_EQ(nhgen::sat(-7.0), -1.0);
  EXPECT_TRUE(std::isnan(nhgen::sat(std::nan(""))));
  EXPECT_EQ(nhgen::max2(1.0, 2.0), 2.0);
  EXPECT_EQ(nhgen::min2(1.0, 2.0), 1.0);
  EXPECT_TRUE(std::isnan(nhgen::max2(std::nan(""), 2.0)));
  EXPECT_TRUE(std::isnan(nhgen::min2(2.0, std::nan(""))));
  static_assert(nhgen::sgn(-2.0) == -1.0 && nhgen::sat(0.5) == 0.5, "constexpr");
}

// ---------------------------------------------------------------- integrators
// Global error of RK4 over a fixed horizon with n steps.
template <class Plant, std::size_t N>
double rk4_global_error(std::array<double, N> x, double T, int n, const std::array<double, N>& exact) {
  const std::array<double, 1> u{0.0};
  const double h = T / n;
  for (int k = 0; k < n; ++k) nhgen::rk4_step<Plant>(k * h, h, x, u);
  double e = 0;
  for (std::size_t i = 0; i < N; ++i) e = std::max(e, std::abs(x[i] - exact[i]));
  return e;
}

TEST(RuntimeRk4, FourthOrderOnDecay) {
  const std::array<double, 1> x0{1.0}, exact{std::exp(-2.0)};
  const double e1 = rk4_global_error<nhgen_test::decay_plant>(x0, 2.0, 20, exact);
  const double e2 = rk4_global_error<nhgen_test::decay_plant>(x0, 2.0, 40, exact);
  const double e3 = rk4_global_error<nhgen_test::decay_plant>(x0, 2.0, 80, exact);
  EXPECT_NEAR(e1 / e2, 16.0, 1.0);
  EXPECT_NEAR(e2 / e3, 16.0, 0.5);
}

TEST(RuntimeRk4, FourthOrderOnRotation) {
  const double T = 2 * M_PI;
  const std::array<double, 2> x0{1.0, 0.0}, exact{std::cos(T), std::sin(T)};
  const double e1 = rk4_global_error<nhgen_test::rotation_plant>(x0, T, 32, exact);
  const double e2 = rk4_global_error<nhgen_test::rotation_plant>(x0, T, 64, exact);
  const double e3 = rk4_global_error<nhgen_test::rotation_plant>(x0, T, 128, exact);
  EXPECT_NEAR(e1 / e2, 16.0, 1.0);
  EXPECT_NEAR(e2 / e3, 16.0, 0.5);
}

TEST(RuntimeRk4, SubstepsMatchSmallerSteps) {
  // 4 substeps of a period are exactly 4 rk4_steps of a quarter period.
  nhgen::Rk4Integrator<nhgen_test::pendulum_plant, 2, 1> integ(4);
  std::array<double, 2> a{0.3, -0.2}, b = a;
  const std::array<double, 1> u{0.2};
  integ.advance(0.0, 0.1, a, u);
  for (int s = 0; s < 4; ++s) nhgen::rk4_step<nhgen_test::pendulum_plant>(s * 0.025, 0.025, b, u);
  EXPECT_EQ(a, b);
  EXPECT_EQ(integ.accepted_steps(), 4);
}

TEST(RuntimeAdaptive, MatchesRk4OnSmoothProblem) {
  // Damped pendulum with a held torque over 10 s in periods of 0.1 s: the adaptive
  // Dormand-Prince run (tol 1e-12) against RK4 with 1e4 steps (error ~1e-13).
  nhgen::AdaptiveOptions ao;
  ao.abs_tol = ao.rel_tol = 1e-12;
  nhgen::AdaptiveIntegrator<nhgen_test::pendulum_plant, 2, 1> adaptive(ao);
  nhgen::Rk4Integrator<nhgen_test::pendulum_plant, 2, 1> rk4(100);
  std::array<double, 2> xa{1.0, 0.0}, xr = xa;
  for (int k = 0; k < 100; ++k) {
    const std::array<double, 1> u{k < 50 ? 0.2 : -0.1};  // a jump in u halfway
    ASSERT_TRUE(adaptive.advance(k * 0.1, 0.1, xa, u));
    rk4.advance(k * 0.1, 0.1, xr, u);
  }
  EXPECT_NEAR(xa[0], xr[0], 1e-8);
  EXPECT_NEAR(xa[1], xr[1], 1e-8);
  EXPECT_GT(adaptive.accepted_steps(), 100);
}

TEST(RuntimeAdaptive, ExactOnRotation) {
  nhgen::AdaptiveIntegrator<nhgen_test::rotation_plant, 2, 1> adaptive;
  std::array<double, 2> x{1.0, 0.0};
  const std::array<double, 1> u{0.0};
  for (int k = 0; k < 10; ++k) ASSERT_TRUE(adaptive.advance(k * 0.5, 0.5, x, u));
  EXPECT_NEAR(x[0], std::cos(5.0), 1e-8);
  EXPECT_NEAR(x[1], std::sin(5.0), 1e-8);
}

TEST(RuntimeAdaptive, ClosedLoopMatchesRk4) {
  SimOptions rk4, ad;
  ad.integrator = nhgen::Integrator::adaptive;
  ad.adaptive.abs_tol = ad.adaptive.rel_tol = 1e-12;
  const RunResult a = nhgen::simulate<Sigma3>({1, 1, 1}, rk4);
  const RunResult b = simulate_any<Sigma3>({1, 1, 1}, ad);
  ASSERT_TRUE(a.converged && b.converged);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(a.final_state[i], b.final_state[i], 1e-10);
  EXPECT_NEAR(a.control_effort, b.control_effort, 1e-8);
  EXPECT_NEAR(a.chattering, b.chattering, 1e-8);
  EXPECT_DOUBLE_EQ(*a.settling_time, *b.settling_time);
  EXPECT_EQ(a.rejected_steps, 0);                 // RK4 rejects nothing
  EXPECT_EQ(a.integrator_steps, a.steps);         // one RK4 step per period (no substeps)
  EXPECT_GE(b.integrator_steps, b.steps);         // at least one accepted step per period
}

TEST(RuntimeAdaptive, OnlyThroughItsOwnHeader) {
  // nhgen/simulate.hpp is RK4 only (standard library only); the adaptive loop is nhgen_odeint/adaptive.hpp
  SimOptions ad;
  ad.integrator = nhgen::Integrator::adaptive;
  EXPECT_THROW(nhgen::simulate<Sigma3>({1, 1, 1}, ad), std::invalid_argument);
}

// ---------------------------------------------------------------- the CompiledModel interface
TEST(RuntimeCompiledModel, InfoIsTheMeta) {
  const nhgen::ModelInfo i = nhgen::model_info<Car4>();
  using M = Car4::meta;
  EXPECT_EQ(i.system, M::system);
  EXPECT_EQ(i.nx, 4u);
  EXPECT_EQ(i.nu, static_cast<std::size_t>(M::nu));
  EXPECT_EQ(i.nz, static_cast<std::size_t>(M::nz));
  EXPECT_EQ(i.dt, M::dt);
  EXPECT_EQ(i.t_final, M::t_final);
  ASSERT_EQ(i.state_names.size(), 4u);
  EXPECT_EQ(i.state_names[0], M::state_names[0]);
  EXPECT_EQ(i.mode_names.size(), static_cast<std::size_t>(M::nmodes));
}

TEST(RuntimeCompiledModel, SameRunsAsTheTemplates) {
  // the function pointers run the very loops simulate<Model> and simulate_adaptive<Model> run: same bits
  const nhgen::CompiledModel m = nhgen::compiled_model<Sigma3>(&nhgen::simulate_adaptive_from<Sigma3>);
  const double x0[3] = {0.5, -0.5, 0.2};
  for (auto integ : {nhgen::Integrator::rk4, nhgen::Integrator::adaptive}) {
    SimOptions o;
    o.integrator = integ;
    const RunResult a = m.simulate(x0, o), b = simulate_any<Sigma3>({0.5, -0.5, 0.2}, o);
    EXPECT_EQ(a.final_state, b.final_state) << nhgen::to_string(integ);
    EXPECT_EQ(a.control_effort, b.control_effort);
    EXPECT_EQ(a.integrator_steps, b.integrator_steps);
  }
  SimOptions ad;
  ad.integrator = nhgen::Integrator::adaptive;
  EXPECT_THROW(nhgen::compiled_model<Sigma3>().simulate(x0, ad), std::invalid_argument);  // built without it
}

// ---------------------------------------------------------------- metrics and checks
TEST(RuntimeSimulate, MetricsOfPrescribedInput) {
  const RunResult r = nhgen::simulate<nhgen_test::prescribed>({0.0});
  EXPECT_FALSE(r.abort_reason);
  EXPECT_EQ(r.steps, 300);
  EXPECT_NEAR(r.t_end, 3.0, 1e-12);
  EXPECT_NEAR(r.control_effort, 2.75, 1e-12);  // (1 + 0.25) 1 + (1 + 0.25) 1 + 0.25 * 1
  EXPECT_NEAR(r.chattering, 3.0, 1e-12);       // jumps 1 -> -1 -> 0
  EXPECT_EQ(r.max_abs_input, 1.0);
  EXPECT_NEAR(r.final_state[0], 0.0, 1e-12);
  EXPECT_TRUE(r.converged);
  ASSERT_TRUE(r.settling_time);
  EXPECT_NEAR(*r.settling_time, 1.50, 1e-12);  // last outside |x| > 0.505: k = 149
  EXPECT_EQ(r.final_mode, 2);
  EXPECT_EQ(r.time_near_singular, 0.0);
  EXPECT_TRUE(std::isinf(r.min_singular_margin));
  EXPECT_TRUE(r.events.empty());
}

// The actuator's range (meta::input_lo/hi) is applied before the plant; the
// times at and beyond it are counted (closed form in tests/runtime/test_models.hpp).
TEST(RuntimeSimulate, InputLimitsSaturateThePlantAndAreTimed) {
  const RunResult r = nhgen::simulate<nhgen_test::saturated>({1.0});
  EXPECT_FALSE(r.abort_reason);
  EXPECT_EQ(r.max_abs_input, 1.0);
  EXPECT_NEAR(r.time_clipped, 0.90, 1e-12);
  EXPECT_NEAR(r.time_at_limit, 0.91, 1e-12);
  // from x(0.9) = 0.1 the loop is linear (RK4 with u held: x_k+1 = x_k (1 - 0.1), exactly)
  EXPECT_NEAR(r.final_state[0], 0.1 * std::pow(0.9, 110), 1e-12);
  EXPECT_TRUE(nhgen::has_input_limits<nhgen_test::saturated::meta>::value);
  EXPECT_FALSE(nhgen::has_input_limits<nhgen_test::decay::meta>::value);
  const nhgen::ModelInfo info = nhgen::model_info<nhgen_test::saturated>();
  EXPECT_EQ(info.input_lo, std::vector<double>{-1.0});
  EXPECT_EQ(info.input_hi, std::vector<double>{2.0});
}

TEST(RuntimeSimulate, SettlingTimeDefinition) {
  // e^-t crosses 0.5 at ln 2 = 0.693: samples k <= 69 are outside, so t_s = 0.70.
  const RunResult r = nhgen::simulate<nhgen_test::decay>({1.0});
  ASSERT_TRUE(r.converged);
  EXPECT_NEAR(*r.settling_time, 0.70, 1e-12);
  EXPECT_NEAR(r.final_norm, std::exp(-2.0), 1e-9);
  // Always inside: 0.
  const RunResult in = nhgen::simulate<nhgen_test::decay>({0.4});
  ASSERT_TRUE(in.converged);
  EXPECT_EQ(*in.settling_time, 0.0);
  // Still outside at t_final: not converged, no settling time (sign does not matter).
  SimOptions shorter;
  shorter.t_final = 0.5;
  const RunResult out = nhgen::simulate<nhgen_test::decay>({-1.0}, shorter);
  EXPECT_FALSE(out.converged);
  EXPECT_FALSE(out.settling_time);
  EXPECT_FALSE(out.abort_reason);
  EXPECT_EQ(out.failure_reason(), "not_settled");
  EXPECT_EQ(out.steps, 50);
}

TEST(RuntimeSimulate, DomainExitAbortsWithEvent) {
  const RunResult r = nhgen::simulate<nhgen_test::ramp<0>>({0.0, 0.3});
  EXPECT_FALSE(r.converged);
  ASSERT_TRUE(r.abort_reason);
  EXPECT_EQ(*r.abort_reason, EventKind::left_domain);
  ASSERT_EQ(r.events.size(), 2u);
  EXPECT_EQ(r.events[0].kind, EventKind::near_singular);  // x1 = 0.625, |x1 - 0.75| < 0.2
  EXPECT_EQ(r.events[0].t, 0.625);
  EXPECT_EQ(r.events[0].state, (std::vector<double>{0.625, 0.3}));
  EXPECT_EQ(r.events[1].kind, EventKind::left_domain);
  EXPECT_EQ(r.events[1].t, 1.0);
  EXPECT_EQ(r.events[1].state, (std::vector<double>{1.0, 0.3}));
  EXPECT_EQ(r.t_end, 1.0);
  EXPECT_EQ(r.steps, 8);
  EXPECT_EQ(r.time_near_singular, 0.375);  // samples 0.625, 0.75, 0.875
  EXPECT_EQ(r.min_singular_margin, 0.0);
  EXPECT_FALSE(r.settling_time);
  EXPECT_EQ(r.failure_reason(), "left_domain");
}

TEST(RuntimeSimulate, NonFiniteInputAborts) {
  const RunResult r = nhgen::simulate<nhgen_test::ramp<1>>({0.0, 0.0});
  ASSERT_TRUE(r.abort_reason);
  EXPECT_EQ(*r.abort_reason, EventKind::nonfinite_input);
  ASSERT_FALSE(r.events.empty());
  EXPECT_EQ(r.events.back().t, 0.625);
  EXPECT_EQ(r.events.back().state, (std::vector<double>{0.625, 0.0}));
  EXPECT_FALSE(r.converged);
}

TEST(RuntimeSimulate, NonFiniteStateAborts) {
  // The step from t = 0.375 evaluates the rhs at t = 0.5 (its last stage): x(0.5) is NaN.
  const RunResult r = nhgen::simulate<nhgen_test::ramp<2>>({0.0, 0.0});
  ASSERT_TRUE(r.abort_reason);
  EXPECT_EQ(*r.abort_reason, EventKind::nonfinite_state);
  ASSERT_EQ(r.events.size(), 1u);
  EXPECT_EQ(r.events[0].t, 0.5);
  EXPECT_TRUE(std::isnan(r.events[0].state[0]));
  EXPECT_EQ(r.events[0].state[1], 0.0);
  EXPECT_TRUE(std::isnan(r.final_norm));
  EXPECT_EQ(r.steps, 4);
  // The JSON of such a run is still valid (NaN as null).
  const std::string j = nhgen::run_summary_json(nhgen::summary_info(nhgen::model_info<nhgen_test::ramp<2>>(), {}), {r});
  const Json doc = parse_json(j);
  EXPECT_EQ(doc["runs"][0]["final_norm"].type, Json::null);
  EXPECT_EQ(doc["runs"][0]["events"][0]["state"][0].type, Json::null);
  EXPECT_EQ(doc["runs"][0]["events"][0]["kind"].s, "nonfinite_state");
  EXPECT_EQ(doc["runs"][0]["reason"].s, "nonfinite_state");
}

TEST(RuntimeSimulate, AdaptiveReportsNaNAsState) {
  SimOptions o;
  o.integrator = nhgen::Integrator::adaptive;
  const RunResult r = simulate_any<nhgen_test::ramp<2>>({0.0, 0.0}, o);
  ASSERT_TRUE(r.abort_reason);
  EXPECT_TRUE(*r.abort_reason == EventKind::nonfinite_state || *r.abort_reason == EventKind::integrator_failure);
  EXPECT_EQ(r.events.back().t, 0.5);
}

// ---------------------------------------------------------------- reference closed loop
TEST(RuntimeSigmaProcess, ConvergesFromOneOneOne) {
  const RunResult r = nhgen::simulate<Sigma3>({1, 1, 1});
  ASSERT_TRUE(r.converged) << r.failure_reason();
  // Reference: settling to |x| < 1e-3 about 6.9 s, max|u| 5.0, effort ~3.8, TV ~8.7.
  // x1 = (1 - dt)^k exactly, so |x| <= 1e-3 from k = 6905 on (x1 dominates).
  EXPECT_NEAR(*r.settling_time, 6.905, 1e-9);
  EXPECT_DOUBLE_EQ(r.max_abs_input, 5.0);  // u2(0) = -5.5 + 10.5
  EXPECT_NEAR(r.control_effort, 3.8437514438, 1e-6);  // independent Python RK4: 3.84375144381
  EXPECT_NEAR(r.control_effort, 3.8, 0.05 * 3.8);
  EXPECT_NEAR(r.chattering, 8.6577202810, 1e-6);      // Python: 8.65772028101
  EXPECT_NEAR(r.chattering, 8.7, 0.05 * 8.7);
  EXPECT_NEAR(r.final_state[0], std::pow(1 - 1e-3, 10000), 1e-15);
  EXPECT_NEAR(r.final_norm, 4.5173356763e-05, 1e-12);
  EXPECT_EQ(r.time_near_singular, 0.0);
  EXPECT_TRUE(r.events.empty());
  EXPECT_EQ(r.steps, 10000);
}

TEST(RuntimeSigmaProcess, UnicycleInOwnCoordinatesMatchesChained) {
  // z(0) = (1, 1, 1); (x, y) -> (z2, z3) is a rotation, so |x| is the chained |z|.
  const double c = std::cos(1.0), s = std::sin(1.0);
  const RunResult u = nhgen::simulate<Unicycle>({c + s, s - c, 1.0});
  const RunResult z = nhgen::simulate<Sigma3>({1, 1, 1});
  ASSERT_TRUE(u.converged) << u.failure_reason();
  EXPECT_NEAR(*u.settling_time, *z.settling_time, 1e-9);
  EXPECT_NEAR(u.final_norm, z.final_norm, 1e-9);
  EXPECT_NEAR(u.max_abs_input, 4.0, 1e-12);  // v(0) = 5 + 1 * (-1)
  // Near the singular set th = 0 (threshold 1e-4) from k = 9206: 794 samples.
  ASSERT_FALSE(u.events.empty());
  EXPECT_EQ(u.events[0].kind, EventKind::near_singular);
  EXPECT_NEAR(u.events[0].t, 9.206, 1e-9);
  EXPECT_NEAR(u.time_near_singular, 0.794, 1e-9);
  EXPECT_TRUE(u.converged);  // being near it is not a failure
}

TEST(RuntimeSigmaProcess, NoHeapInTheLoop) {
  // Allocations per run (the result's vectors) must not grow with the number of steps.
  for (auto integ : {nhgen::Integrator::rk4, nhgen::Integrator::adaptive}) {
    SimOptions shortrun, longrun;
    shortrun.integrator = longrun.integrator = integ;
    shortrun.t_final = 1.0;
    longrun.t_final = 8.0;
    const long long a0 = g_allocations;
    const RunResult s = simulate_any<Sigma3>({1, 1, 1}, shortrun);
    const long long a1 = g_allocations;
    const RunResult l = simulate_any<Sigma3>({1, 1, 1}, longrun);
    const long long a2 = g_allocations;
    EXPECT_EQ(s.steps, 1000);
    EXPECT_EQ(l.steps, 8000);
    EXPECT_EQ(a1 - a0, a2 - a1) << nhgen::to_string(integ);
    EXPECT_LE(a1 - a0, 4);  // initial_condition, final_state
  }
}

TEST(RuntimeSigmaProcess, CarConverges) {
  // The 4-state car through its chained form (tests/runtime/car4_model.hpp).
  const RunResult r = nhgen::simulate<Car4>({1.0, 0.5, 0.2, 0.0});
  ASSERT_TRUE(r.converged) << r.failure_reason();
  EXPECT_LT(*r.settling_time, 8.0);
  EXPECT_EQ(r.steps, 12000);
}

// Closed-loop RK4 steps per second of one model, single thread, no logging.
template <class Model>
double steps_per_second(const typename nhgen::model_traits<Model>::state& x0, int reps) {
  using Clock = std::chrono::steady_clock;
  long long steps = 0;
  double sink = 0;
  const auto t0 = Clock::now();
  for (int rep = 0; rep < reps; ++rep) {
    const RunResult r = nhgen::simulate<Model>(x0);
    steps += r.steps;
    sink += r.final_norm;
  }
  const double sec = std::chrono::duration<double>(Clock::now() - t0).count();
  EXPECT_TRUE(std::isfinite(sink));
  return static_cast<double>(steps) / sec;
}

TEST(RuntimeSigmaProcess, StepsPerSecond) {
  // Not a benchmark gate (machines differ, and this one may be busy): prints the
  // rates and checks they are sane. Most of the car's time is libm (sin, cos, tan).
  const double sigma = steps_per_second<Sigma3>({1, 1, 1}, 50);
  const double uni = steps_per_second<Unicycle>({1.3818, 0.3012, 1.0}, 50);
  const double car = steps_per_second<Car4>({1.0, 0.5, 0.2, 0.0}, 20);
  std::printf("[ rate     ] RK4 closed-loop steps/s: sigma3 %.3g, unicycle %.3g, car4 %.3g\n", sigma, uni, car);
  RecordProperty("sigma3_steps_per_s", std::to_string(sigma));
  RecordProperty("unicycle_steps_per_s", std::to_string(uni));
  RecordProperty("car4_steps_per_s", std::to_string(car));
  EXPECT_GT(sigma, 1e5);
  EXPECT_GT(uni, 1e5);
  EXPECT_GT(car, 1e5);
}

// ---------------------------------------------------------------- CSV
TEST(RuntimeCsv, HeaderAndRowCount) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  auto log = nhgen::CsvLogger::for_model(nhgen::model_info<nhgen_test::prescribed>(), f);
  SimOptions o;
  o.log_stride = 7;
  const RunResult r = nhgen::simulate<nhgen_test::prescribed>({0.0}, o, &log);
  const std::string text = slurp(f);
  std::fclose(f);
  std::istringstream in(text);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  ASSERT_FALSE(lines.empty());
  EXPECT_EQ(lines[0], "t,x,z,u1,u2,count,mode");
  // k = 0, 7, ..., 294 (43 rows) plus the final sample at t = 3.
  EXPECT_EQ(lines.size(), 1u + 43u + 1u);
  EXPECT_EQ(log.rows(), 44);
  EXPECT_EQ(lines[1], "0,0,0,1,0.5,0,0");
  EXPECT_EQ(lines[2].substr(0, 5), "0.07,");
  EXPECT_EQ(lines.back().substr(0, 2), "3,");
  EXPECT_TRUE(r.converged);
}

// The logger formats with std::to_chars(general, 10): the bytes printf's
// "%.10g" gives, for ordinary, tiny, huge, negative-zero and non-finite values.
TEST(RuntimeCsv, NumbersAreWhatPrintfWrites) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  nhgen::CsvLogger log(f, {"a", "b", "c"}, {}, {}, {});
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> mant(-1, 1), expo(-320, 308);
  std::vector<std::array<double, 4>> rows = {{0.0, -0.0, 1e-310, -1.5e308},
                                             {NAN, -NAN, INFINITY, -INFINITY},
                                             {1.0 / 3, 123456789012.0, 0.1, 9.9999999995}};
  for (int k = 0; k < 3000; ++k)
    rows.push_back({mant(rng) * std::pow(10.0, expo(rng)), mant(rng), mant(rng) * 1e6, std::ldexp(mant(rng), -1070)});
  std::string expected = "t,a,b,c,mode\n";
  char buf[64];
  for (const auto& r : rows) {
    log.row(r[0], &r[1], nullptr, nullptr, nullptr, 7);
    for (size_t i = 0; i < 4; ++i) {
      std::snprintf(buf, sizeof buf, i ? ",%.10g" : "%.10g", r[i]);
      expected += buf;
    }
    expected += ",7\n";
  }
  std::fflush(f);
  EXPECT_EQ(slurp(f), expected);
  std::fclose(f);
}

TEST(RuntimeCsv, ZeroSizeColumnsAndFinalRowOnAbort) {
  std::FILE* f = std::tmpfile();
  auto log = nhgen::CsvLogger::for_model(nhgen::model_info<nhgen_test::decay>(), f);
  SimOptions o;
  o.log_stride = 100;
  nhgen::simulate<nhgen_test::decay>({1.0}, o, &log);
  std::string text = slurp(f);
  std::fclose(f);
  EXPECT_EQ(text.substr(0, text.find('\n')), "t,x,u,mode");
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1 + 2 + 1);  // k = 0, 100, final 200

  f = std::tmpfile();
  auto log2 = nhgen::CsvLogger::for_model(nhgen::model_info<nhgen_test::ramp<0>>(), f);
  nhgen::simulate<nhgen_test::ramp<0>>({0.0, 0.0}, {}, &log2);
  text = slurp(f);
  std::fclose(f);
  EXPECT_EQ(text.substr(0, text.find('\n')), "t,x1,x2,z1,z2,u,mode");
  // rows k = 0..7, then the sample where it left the domain
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1 + 8 + 1);
  EXPECT_NE(text.find("\n1,1,0,1,0,0,0\n"), std::string::npos);
}

// ---------------------------------------------------------------- JSON
TEST(RuntimeJson, WriterEscapesAndFormats) {
  nhgen::JsonWriter w;
  w.begin_object();
  w.key("s").value("a\"b\\c\n\t\x01 é");
  w.key("pi").value(3.141592653589793);
  w.key("tenth").value(0.1);
  w.key("nan").value(std::nan(""));
  w.key("inf").value(HUGE_VAL);
  w.key("none").value(std::optional<double>{});
  w.key("int").value(42);
  w.key("big").value(18446744073709551615ULL);
  w.key("flag").value(false);
  w.key("list").numbers(std::vector<double>{1, -2.5, 1e-300});
  w.key("empty").begin_array().end_array();
  w.key("nested").begin_array();
  w.begin_object().key("k").value(1).end_object();
  w.end_array();
  w.end_object();
  const std::string text = w.str();
  EXPECT_NE(text.find(R"("s": "a\"b\\c\n\t\u0001 é")"), std::string::npos) << text;
  EXPECT_NE(text.find(R"("list": [1, -2.5, 1e-300])"), std::string::npos) << text;
  EXPECT_NE(text.find(R"("empty": [])"), std::string::npos) << text;
  const Json j = parse_json(text);
  EXPECT_EQ(j["s"].s, "a\"b\\c\n\t\x01 é");
  EXPECT_EQ(j["pi"].n, 3.141592653589793);  // %.17g round-trips
  EXPECT_EQ(j["tenth"].n, 0.1);
  EXPECT_EQ(j["nan"].type, Json::null);
  EXPECT_EQ(j["inf"].type, Json::null);
  EXPECT_EQ(j["none"].type, Json::null);
  EXPECT_EQ(j["int"].n, 42);
  EXPECT_EQ(j["flag"].type, Json::boolean);
  EXPECT_EQ(j["list"].a.size(), 3u);
  EXPECT_EQ(j["list"][2].n, 1e-300);
  EXPECT_EQ(j["nested"][0]["k"].n, 1);
}

TEST(RuntimeJson, RunSummaryHasEveryKey) {
  SimOptions o;
  const std::vector<RunResult> runs = {nhgen::simulate<Sigma3>({1, 1, 1}, o),
                                       nhgen::simulate<Sigma3>({0.5, -0.5, 0.2}, o)};
  const Json j = parse_json(nhgen::run_summary_json(nhgen::summary_info(nhgen::model_info<Sigma3>(), o), runs));
  for (const char* k : {"system", "method", "integrator", "dt", "t_final", "success_radius", "runs"})
    EXPECT_TRUE(j.has(k)) << k;
  EXPECT_EQ(j["system"].s, "sigma3");
  EXPECT_EQ(j["method"].s, "sigma_process");
  EXPECT_EQ(j["integrator"].s, "rk4");
  EXPECT_EQ(j["dt"].n, 1e-3);
  ASSERT_EQ(j["runs"].a.size(), 2u);
  const Json& r = j["runs"][0];
  for (const char* k : {"initial_condition", "converged", "final_state", "final_norm", "settling_time",
                        "control_effort", "max_abs_input", "chattering", "time_near_singular", "events"})
    EXPECT_TRUE(r.has(k)) << k;
  EXPECT_TRUE(r["converged"].b);
  EXPECT_EQ(r["settling_time"].n, *runs[0].settling_time);
  EXPECT_EQ(r["control_effort"].n, runs[0].control_effort);  // exact round trip
  EXPECT_EQ(r["final_state"].a.size(), 3u);
  EXPECT_EQ(r["initial_condition"][2].n, 1.0);
  EXPECT_EQ(r["events"].type, Json::array);
}

// ---------------------------------------------------------------- statistics
TEST(RuntimeStats, WilsonInterval) {
  const double z = nhgen::z95, z2 = z * z;
  // s = 0: [0, z^2 / (n + z^2)];  s = n: [n / (n + z^2), 1]  (closed forms).
  auto lo0 = nhgen::wilson_interval(0, 10);
  EXPECT_EQ(lo0.lo, 0.0);
  EXPECT_NEAR(lo0.hi, z2 / (10 + z2), 1e-15);
  EXPECT_NEAR(lo0.hi, 0.277532799863, 1e-11);
  auto all = nhgen::wilson_interval(10, 10);
  EXPECT_NEAR(all.lo, 10 / (10 + z2), 1e-15);
  EXPECT_NEAR(all.lo, 0.722467200137, 1e-11);
  EXPECT_EQ(all.hi, 1.0);
  // 8/10: centre (0.8 + 0.192073) / 1.384146 = 0.716740, half 0.226578.
  auto i = nhgen::wilson_interval(8, 10);
  EXPECT_NEAR(i.lo, 0.490162471537, 1e-11);
  EXPECT_NEAR(i.hi, 0.943317848546, 1e-11);
  auto j = nhgen::wilson_interval(95, 100);
  EXPECT_NEAR(j.lo, 0.888249530768, 1e-11);
  EXPECT_NEAR(j.hi, 0.978456320846, 1e-11);
  auto half = nhgen::wilson_interval(1, 2);  // symmetric about 1/2
  EXPECT_NEAR(half.lo + half.hi, 1.0, 1e-15);
  EXPECT_NEAR(half.lo, 0.094531205734, 1e-11);
  auto none = nhgen::wilson_interval(0, 0);
  EXPECT_EQ(none.lo, 0.0);
  EXPECT_EQ(none.hi, 1.0);
}

// describe() and the statistics behind it: tests/sweep_test.cpp

// ---------------------------------------------------------------- sweep
TEST(RuntimeSweep, SamplesDependOnSeedAndIndexOnly) {
  const double lo[3] = {-1, 0, 10}, hi[3] = {1, 0, 20};
  double a[3], b[3], c[3];
  nhgen::sample_box(42, 7, lo, hi, a, 3);
  for (std::uint64_t i = 0; i < 100; ++i) nhgen::sample_box(42, i, lo, hi, c, 3);  // order does not matter
  nhgen::sample_box(42, 7, lo, hi, b, 3);
  EXPECT_EQ(std::vector<double>(a, a + 3), std::vector<double>(b, b + 3));
  nhgen::sample_box(43, 7, lo, hi, c, 3);
  EXPECT_NE(a[0], c[0]);
  EXPECT_EQ(a[1], 0.0);  // a degenerate side stays put
  double mean = 0;
  for (std::uint64_t i = 0; i < 10000; ++i) {
    nhgen::sample_box(1, i, lo, hi, c, 3);
    ASSERT_TRUE(c[0] >= -1 && c[0] < 1 && c[2] >= 10 && c[2] < 20);
    mean += c[0] / 10000;
  }
  EXPECT_NEAR(mean, 0.0, 0.03);  // uniform on [-1, 1]: sd of the mean 0.0058
}

TEST(RuntimeSweep, IdenticalForAnyThreadCount) {
  // The unicycle over a box reaching th = 0: large inputs, some runs leave the domain.
  nhgen::SweepOptions o;
  o.samples = 64;
  o.seed = 2024;
  o.progress = false;
  o.max_failures = 5;
  const std::vector<double> lo = {-1, -1, -0.5}, hi = {1, 1, 1.5};
  std::vector<std::string> docs;
  nhgen::SweepResult first;
  for (int threads : {1, 2, 3}) {
    o.threads = threads;
    const nhgen::SweepResult s = nhgen::sweep(nhgen::compiled_model<Unicycle>(), lo, hi, o);
    EXPECT_EQ(s.threads, threads);
    docs.push_back(nhgen::sweep_summary_json(nhgen::summary_info(nhgen::model_info<Unicycle>(), o.sim), s));
    if (threads == 1) first = s;
  }
  EXPECT_EQ(docs[0], docs[1]);
  EXPECT_EQ(docs[0], docs[2]);
  EXPECT_EQ(first.samples, 64);
  EXPECT_EQ(first.successes + first.failures_total, 64);
  const auto& oc = first.outcomes;
  EXPECT_EQ(oc.converged + oc.not_settled + oc.nonfinite_state + oc.left_domain + oc.nonfinite_input +
                oc.integrator_failure,
            64);
  EXPECT_GT(first.successes, 0);
  EXPECT_GT(first.failures_total, 0) << "the box was chosen to produce some failures";
  EXPECT_LE(first.failures.size(), 5u);
  for (std::size_t i = 1; i < first.failures.size(); ++i)
    EXPECT_LT(first.failures[i - 1].index, first.failures[i].index);
  const nhgen::ProportionInterval ci = nhgen::wilson_interval(first.successes, 64);
  EXPECT_EQ(first.ci95.lo, ci.lo);
  EXPECT_EQ(first.ci95.hi, ci.hi);
  // A failure's initial condition is sample_box(seed, index).
  if (!first.failures.empty()) {
    double x[3];
    nhgen::sample_box(2024, static_cast<std::uint64_t>(first.failures[0].index), lo.data(), hi.data(), x, 3);
    EXPECT_EQ(first.failures[0].initial_condition, std::vector<double>(x, x + 3));
    // ... and simulating it again gives the same failure.
    const RunResult again = nhgen::simulate<Unicycle>({x[0], x[1], x[2]}, o.sim);
    EXPECT_EQ(again.failure_reason(), first.failures[0].reason);
  }
  const Json j = parse_json(docs[0]);
  for (const char* k : {"samples", "seed", "success_rate", "ci95", "failures", "settling_time", "outcomes"})
    EXPECT_TRUE(j.has(k)) << k;
  EXPECT_EQ(j["ci95"].a.size(), 2u);
  EXPECT_EQ(j["seed"].n, 2024);
  EXPECT_FALSE(j.has("threads"));
}

TEST(RuntimeSweep, RejectsWrongBox) {
  nhgen::SweepOptions o;
  o.samples = 1;
  EXPECT_THROW(nhgen::sweep(nhgen::compiled_model<Sigma3>(), {0, 0}, {1, 1}, o), std::invalid_argument);
}

// ---------------------------------------------------------------- atomic files and the command line
TEST(RuntimeFiles, AtomicFileAppearsOnlyOnCommit) {
  TempDir d;
  const fs::path p = d.path / "out.txt";
  {
    nhgen::AtomicFile f(p);
    ASSERT_TRUE(f);
    std::fputs("half", f.get());
    EXPECT_FALSE(fs::exists(p));
  }  // no commit: nothing there, no temporary left
  EXPECT_FALSE(fs::exists(p));
  EXPECT_TRUE(fs::is_empty(d.path));
  ASSERT_TRUE(nhgen::write_file_atomic(p, "whole\n"));
  EXPECT_EQ(read_file(p), "whole\n");
  ASSERT_TRUE(nhgen::write_file_atomic(p, "replaced\n"));
  EXPECT_EQ(read_file(p), "replaced\n");
  EXPECT_EQ(std::distance(fs::directory_iterator(d.path), fs::directory_iterator{}), 1);
  EXPECT_FALSE(nhgen::write_file_atomic(d.path / "no_such_dir" / "x.txt", "x"));
}

TEST(RuntimeCli, RunWritesSummaryAndCsv) {
  TempDir d;
  const fs::path out = d.path / "run_out";
  ASSERT_EQ(run_sim({"sim", "run", "--out", out.string(), "--log-stride", "100"}), 0);
  ASSERT_TRUE(fs::exists(out / "summary.json"));
  ASSERT_TRUE(fs::exists(out / "run_0.csv"));
  ASSERT_TRUE(fs::exists(out / "run_1.csv"));
  EXPECT_EQ(std::distance(fs::directory_iterator(out), fs::directory_iterator{}), 3);  // no temporaries
  const auto lines = read_lines(out / "run_0.csv");
  EXPECT_EQ(lines[0], "t,x1,x2,x3,z1,z2,z3,u1,u2,xi2,xi3,mode");
  EXPECT_EQ(lines.size(), 1u + 100u + 1u);
  const Json j = parse_json(read_file(out / "summary.json"));
  EXPECT_EQ(j["runs"].a.size(), 2u);
  EXPECT_NEAR(j["runs"][0]["settling_time"].n, 6.905, 1e-9);
  EXPECT_EQ(j["integrator"].s, "rk4");

  ASSERT_EQ(run_sim({"sim", "run", "--out=" + out.string(), "--integrator", "adaptive"}), 0);
  EXPECT_EQ(parse_json(read_file(out / "summary.json"))["integrator"].s, "adaptive");
}

// The initial conditions run on parallel threads: the same files, byte for
// byte, on one thread, two, or one per hardware thread; a CSV that cannot be
// written is said, exit 1, whichever thread ran it.
TEST(RuntimeCli, RunOnAnyNumberOfThreadsWritesTheSameFiles) {
  TempDir d;
  const auto files = [](const fs::path& dir) {
    return read_file(dir / "summary.json") + read_file(dir / "run_0.csv") + read_file(dir / "run_1.csv");
  };
  ASSERT_EQ(run_sim({"sim", "run", "--out", (d.path / "one").string(), "--threads", "1"}), 0);
  ASSERT_EQ(run_sim({"sim", "run", "--out", (d.path / "two").string(), "--threads", "2"}), 0);
  ASSERT_EQ(run_sim({"sim", "run", "--out", (d.path / "all").string()}), 0);
  const std::string once = files(d.path / "one");
  EXPECT_EQ(parse_json(read_file(d.path / "one" / "summary.json"))["runs"].a.size(), 2u);
  EXPECT_EQ(files(d.path / "two"), once);
  EXPECT_EQ(files(d.path / "all"), once);
  fs::create_directories(d.path / "blocked" / "run_1.csv");  // a folder where the second CSV goes
  EXPECT_EQ(run_sim({"sim", "run", "--out", (d.path / "blocked").string(), "--threads", "2"}), 1);
  EXPECT_FALSE(fs::exists(d.path / "blocked" / "summary.json"));
  EXPECT_EQ(run_sim({"sim", "run", "--out", (d.path / "x").string(), "--threads", "-1"}), 2);
}

TEST(RuntimeCli, SweepWritesJson) {
  TempDir d;
  ASSERT_EQ(run_sim({"sim", "sweep", "--samples", "12", "--seed", "5", "--threads", "2", "--out",
                     d.path.string(), "--no-progress"}),
            0);
  const Json j = parse_json(read_file(d.path / "sweep.json"));
  EXPECT_EQ(j["samples"].n, 12);
  EXPECT_EQ(j["seed"].n, 5);
  EXPECT_EQ(j["box"]["lo"][0].n, 0.2);
  const std::string once = read_file(d.path / "sweep.json");
  ASSERT_EQ(run_sim({"sim", "sweep", "--samples", "12", "--seed", "5", "--threads", "1", "--out",
                     d.path.string(), "--no-progress"}),
            0);
  EXPECT_EQ(read_file(d.path / "sweep.json"), once);
  // defaults compiled in: 20 samples, seed 7
  ASSERT_EQ(run_sim({"sim", "sweep", "--out", d.path.string(), "--no-progress"}), 0);
  const Json k = parse_json(read_file(d.path / "sweep.json"));
  EXPECT_EQ(k["samples"].n, 20);
  EXPECT_EQ(k["seed"].n, 7);
}

TEST(RuntimeCli, BadArgumentsExitTwo) {
  EXPECT_EQ(run_sim({"sim"}), 2);
  EXPECT_EQ(run_sim({"sim", "fly"}), 2);
  EXPECT_EQ(run_sim({"sim", "run"}), 2);                                  // --out missing
  EXPECT_EQ(run_sim({"sim", "run", "--out"}), 2);                         // value missing
  EXPECT_EQ(run_sim({"sim", "run", "--out", "x", "--integrator", "euler"}), 2);
  EXPECT_EQ(run_sim({"sim", "run", "--out", "x", "--samples", "3"}), 2);  // a sweep option
  EXPECT_EQ(run_sim({"sim", "sweep", "--out", "x", "--samples", "-3"}), 2);
  EXPECT_EQ(run_sim({"sim", "sweep", "--out", "x", "--samples", "3x"}), 2);
  EXPECT_EQ(run_sim({"sim", "sweep", "--out", "x", "--seed", "-1"}), 2);
  EXPECT_EQ(run_sim({"sim", "bench", "--repeat", "0"}), 2);
  EXPECT_EQ(run_sim({"sim", "--help"}), 0);
  EXPECT_EQ(run_sim({"sim", "run", "--help"}), 0);
  EXPECT_FALSE(fs::exists("x"));
}

TEST(RuntimeCli, BenchReportsSteps) { EXPECT_EQ(run_sim({"sim", "bench", "--repeat", "2"}), 0); }

// ---------------------------------------------------------------- the templates
TEST(RuntimeTemplate, RenderedMainRuns) {
  // tests/runtime/sim_main_sigma3.cpp is compiled into this test (as nhgen_rendered_sim_main).
  TempDir d;
  std::string a0 = "sim", a1 = "run", a2 = "--out", a3 = (d.path / "o").string();
  char* argv[] = {a0.data(), a1.data(), a2.data(), a3.data(), nullptr};
  ASSERT_EQ(nhgen_rendered_sim_main(4, argv), 0);
  const Json j = parse_json(read_file(d.path / "o" / "summary.json"));
  ASSERT_EQ(j["runs"].a.size(), 2u);
  EXPECT_EQ(j["runs"][1]["initial_condition"][1].n, -0.5);
  const nhgen::SimConfig c = nhgen_sim_sigma3::config();
  EXPECT_EQ(c.sweep_hi, (std::vector<double>{1.5, 1.0, 1.0}));
  EXPECT_EQ(c.seed, 12345u);
  EXPECT_EQ(c.samples, 500);
}

namespace {
namespace mu = kainjow::mustache;
mu::list literals(std::initializer_list<const char*> v) {
  mu::list l;
  for (const char* s : v) l.push_back(mu::data(std::string(s)));
  return l;
}
std::string render(const fs::path& tmpl, const mu::data& d) {
  mu::mustache m(read_file(tmpl));
  EXPECT_TRUE(m.is_valid()) << m.error_message();
  return m.render(d);
}
}  // namespace

TEST(RuntimeTemplate, SimMainRendersToTheCheckedInFile) {
  mu::data d;
  d.set("system", "sigma3");
  d.set("system_name", "sigma3");
  d.set("includes", literals({"runtime/sigma3_model.hpp"}));
  mu::list ics;
  mu::data ic1, ic2;
  ic1.set("values", literals({"1.0", "1.0", "1.0"}));
  ic2.set("values", literals({"0.5", "-0.5", "0.2"}));
  ics.push_back(ic1);
  ics.push_back(ic2);
  d.set("initial_conditions", ics);
  d.set("sweep_lo", literals({"0.2", "-1.0", "-1.0"}));
  d.set("sweep_hi", literals({"1.5", "1.0", "1.0"}));
  d.set("seed", "12345");
  d.set("samples", "500");
  d.set("nhgen_version", "0.1.0");
  d.set("spec_hash", "test");
  d.set("method", "sigma_process");
  const std::string rendered = render(kSourceDir / "templates" / "sim_main.cpp.mustache", d);
  const fs::path golden = kSourceDir / "tests" / "runtime" / "sim_main_sigma3.cpp";
  if (std::getenv("NHGEN_UPDATE_GOLDEN")) {
    // an update run compares the rendering with itself: it proves nothing, so it does not pass
    ASSERT_TRUE(nhgen::write_file_atomic(golden, rendered));
    FAIL() << "NHGEN_UPDATE_GOLDEN is set: rewrote " << golden << "; review the diff and rerun without it";
  }
  EXPECT_EQ(rendered, read_file(golden)) << "re-render with NHGEN_UPDATE_GOLDEN=1 if the template changed";
  EXPECT_EQ(rendered.find("{{"), std::string::npos);
}

TEST(RuntimeTemplate, CMakeListsRenders) {
  mu::data d;
  d.set("system_name", "sigma3");
  d.set("runtime_dir", "/opt/nhgen/runtime");
  const std::string r = render(kSourceDir / "templates" / "CMakeLists.txt.mustache", d);
  EXPECT_EQ(r.find("{{"), std::string::npos);
  EXPECT_NE(r.find("project(sigma3_sim LANGUAGES CXX)"), std::string::npos);
  EXPECT_NE(r.find("\"/opt/nhgen/runtime\""), std::string::npos);
  EXPECT_NE(r.find("add_executable(${name} main.cpp)"), std::string::npos);
  EXPECT_NE(r.find("nhgen_simulator_executable(sim nhgen_simulator)"), std::string::npos);
  EXPECT_NE(r.find("nhgen_simulator_executable(sim_mpi nhgen_simulator_mpi)"), std::string::npos);
  EXPECT_EQ(r.find("Eigen"), std::string::npos);  // nothing generated uses it
}
