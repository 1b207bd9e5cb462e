// `nhgen sweep` across layouts and with draws, end to end: the same sweep.json
// and sweep_samples.csv for 1 rank x 1 thread, 1 x 2 and 2 x 1 (MPI, mpirun
// started by nhgen), and a sweep over parameter and perturbation draws.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "test_support.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace nhgen {
namespace {

std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

struct Folder {
  fs::path path;
  explicit Folder(const std::string& tag)
      : path(fs::temp_directory_path() / fmt::format("nhgen_sweepcli_{}_{}", tag, ::getpid())) {
    fs::remove_all(path);
  }
  ~Folder() { fs::remove_all(path); }
};

// A command line (not nhgen's): its status, stdout and stderr.
test::CommandResult run_shell(const std::string& cmd) {
  test::forbid_in_unit_tier("a generated simulator");
  test::CommandResult r;
  const fs::path err = fs::temp_directory_path() / fmt::format("nhgen_sweepcli_err_{}", ::getpid());
  FILE* p = popen((cmd + " 2>'" + err.string() + "'").c_str(), "r");
  if (!p) return r;
  char buf[4096];
  for (size_t k; (k = fread(buf, 1, sizeof buf, p)) > 0;) r.out.append(buf, k);
  const int st = pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  r.err = slurp(err);
  fs::remove(err);
  return r;
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream ls(line);
  for (std::string c; std::getline(ls, c, ',');) cells.push_back(c);
  if (!line.empty() && line.back() == ',') cells.push_back("");
  return cells;
}

}  // namespace

TEST(SweepCli, SameFilesForOneRankOrTwoAndOneThreadOrTwo) {
  const std::string spec = test::source_path("tests/report/unicycle_wheel.yaml");
  Folder a("1x1"), b("1x2"), c("2x1");
  auto r = test::run_nhgen(fmt::format("sweep '{}' --samples 300 --threads 1 --out '{}' --quiet", spec, a.path.string()));
  ASSERT_EQ(r.status, 0) << r.err;
  r = test::run_nhgen(fmt::format("sweep '{}' --samples 300 --threads 2 --out '{}' --quiet", spec, b.path.string()));
  ASSERT_EQ(r.status, 0) << r.err;
  r = test::run_nhgen(fmt::format("sweep '{}' --samples 300 --ranks 2 --threads 1 --out '{}' --quiet", spec, c.path.string()));
  if (r.status == 2 && r.err.find("without MPI") != std::string::npos) GTEST_SKIP() << r.err;
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("2 ranks x 1 threads"), std::string::npos) << r.out;
  const std::string one = slurp(a.path / "sweep.json");
  EXPECT_FALSE(one.empty());
  EXPECT_EQ(one, slurp(b.path / "sweep.json"));
  EXPECT_EQ(one, slurp(c.path / "sweep.json"));
  EXPECT_EQ(slurp(a.path / "sweep_samples.csv"), slurp(b.path / "sweep_samples.csv"));
  EXPECT_EQ(slurp(a.path / "sweep_samples.csv"), slurp(c.path / "sweep_samples.csv"));
  EXPECT_FALSE(fs::exists(c.path.parent_path() / ("." + c.path.filename().string() + ".nhgen-sweep")));
}

TEST(SweepCli, RanksAreRefusedWithAReasonWhenTheyCannotRun) {
  Folder d("ranks0");
  const auto r = test::run_nhgen(fmt::format("sweep '{}' --ranks 0 --out '{}'",
                                             test::source_path("tests/report/unicycle_wheel.yaml"), d.path.string()));
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("--ranks"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(d.path));
}

// The plant's r drawn from [0.2, 0.3] and the gust scaled by a normal draw:
// each sample's row carries its draws, the controller keeps r = 0.25, and the
// outcomes differ from a sweep of the nominal plant from the same starts.
TEST(SweepCli, DrawsReachThePlantAndTheFiles) {
  const std::string spec = test::source_path("tests/sweep/wheel_model_error.yaml");
  Folder d("draws"), nominal("nominal");
  auto r = test::run_nhgen(fmt::format("sweep '{}' --out '{}' --quiet", spec, d.path.string()));
  ASSERT_EQ(r.status, 0) << r.err;
  const json s = json::parse(slurp(d.path / "sweep.json"));
  ASSERT_EQ(s["draws"].size(), 2u);
  EXPECT_EQ(s["draws"][0]["name"], "r");
  EXPECT_EQ(s["draws"][0]["distribution"], "uniform");
  EXPECT_EQ(s["draws"][0]["lo"].get<double>(), 0.2);
  EXPECT_EQ(s["draws"][1]["name"], "perturbation_scale");
  EXPECT_EQ(s["draws"][1]["distribution"], "normal");
  EXPECT_EQ(s["draws"][1]["sd"].get<double>(), 0.3);
  // the plant reads its own r, the controller the nominal one
  const std::string plant = slurp(d.path / "code" / "plant.hpp"), controller = slurp(d.path / "code" / "controller.hpp");
  EXPECT_NE(plant.find("plant::g_true_r*"), std::string::npos);
  EXPECT_NE(plant.find("plant::g_perturbation_scale*"), std::string::npos);
  EXPECT_EQ(controller.find("g_true_r"), std::string::npos);
  // a nominal sweep: the same spec without the draws
  std::string text = slurp(spec);
  for (const char* line : {"    parameters: {r: [0.2, 0.3]}\n", "    perturbation_scale: {mean: 1, sd: 0.3}\n"}) {
    const size_t at = text.find(line);
    ASSERT_NE(at, std::string::npos) << line;
    text.erase(at, std::string(line).size());
  }
  fs::create_directories(nominal.path);
  const fs::path plain = nominal.path / "plain.yaml";
  std::ofstream(plain) << text;
  r = test::run_nhgen(fmt::format("sweep '{}' --out '{}' --quiet", plain.string(), (nominal.path / "out").string()));
  ASSERT_EQ(r.status, 0) << r.err;
  std::ifstream drawn(d.path / "sweep_samples.csv"), base(nominal.path / "out" / "sweep_samples.csv");
  std::string dl, bl;
  std::getline(drawn, dl);
  std::getline(base, bl);
  EXPECT_EQ(dl, "index,x,y,theta,r,perturbation_scale,outcome,settling_time,control_effort,max_abs_input,final_norm,"
                "t_end,chattering,time_near_singular,steps");
  long long rows = 0, differ = 0;
  double r_min = 1, r_max = 0;
  while (std::getline(drawn, dl) && std::getline(base, bl)) {
    const auto x = split(dl), y = split(bl);
    ASSERT_EQ(x.size(), 15u) << dl;
    ASSERT_EQ(y.size(), 13u) << bl;
    for (int j = 0; j < 4; ++j) EXPECT_EQ(x[j], y[j]) << "the same index and start";
    const double rv = std::stod(x[4]);
    r_min = std::min(r_min, rv);
    r_max = std::max(r_max, rv);
    differ += x[8] != y[6];  // control effort
    ++rows;
  }
  EXPECT_EQ(rows, 64);
  EXPECT_GE(r_min, 0.2);
  EXPECT_LT(r_max, 0.3);
  EXPECT_GT(r_max - r_min, 0.05) << "64 uniform draws spread over the range";
  EXPECT_EQ(differ, rows) << "every drawn plant differs from the nominal one";
}

}  // namespace nhgen

namespace nhgen {

// The simulator by hand: a journal kept after a finished sweep (what nhgen does
// until DIR is complete) makes a resume run nothing and write the same files.
TEST(SweepCli, AKeptJournalResumesWithNothingToRun) {
  const std::string spec = test::source_path("tests/report/unicycle_wheel.yaml");
  Folder d("kept");
  auto r = test::run_nhgen(fmt::format("sweep '{}' --samples 50 --out '{}' --quiet", spec, (d.path / "out").string()));
  ASSERT_EQ(r.status, 0) << r.err;
  fs::path sim;
  for (const auto& e : fs::directory_iterator(d.path / "out" / "code"))
    if (e.path().filename().string().rfind("sim-", 0) == 0) sim = e.path();
  ASSERT_FALSE(sim.empty());
  const fs::path j = d.path / "journal", a = d.path / "a", b = d.path / "b";
  const std::string base = fmt::format("'{}' sweep --samples 50 --threads 2 --no-progress --journal '{}' --keep-journal", sim.string(), j.string());
  r = run_shell(fmt::format("{} --out '{}'", base, a.string()));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::exists(j / "identity")) << "the journal was kept";
  r = run_shell(fmt::format("{} --out '{}' --resume", base, b.string()));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("resuming: 50 of 50 samples were finished"), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("(50 samples resumed)"), std::string::npos) << r.out;
  EXPECT_EQ(slurp(a / "sweep.json"), slurp(b / "sweep.json"));
  EXPECT_EQ(slurp(a / "sweep_samples.csv"), slurp(b / "sweep_samples.csv"));
  EXPECT_EQ(slurp(a / "sweep.json"), slurp(d.path / "out" / "sweep.json")) << "nhgen's own sweep wrote the same";
  // without --keep-journal a finished sweep removes it
  r = run_shell(fmt::format("'{}' sweep --samples 50 --no-progress --journal '{}' --out '{}'", sim.string(),
                                    j.string(), (d.path / "c").string()));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_FALSE(fs::exists(j));
}

}  // namespace nhgen

namespace nhgen {

// A sweep's samples in SIMD lanes (runtime/nhgen/simulate_lanes.hpp) against
// the same simulator's scalar sweep (--no-lanes), sample by sample: the same
// outcome, steps and settling time, and the same measures but for the ulps of
// SLEEF's sin, cos, tan, cbrt against glibc's. The car has modes, latches and
// a planned pre-phase; the wheel draws its plant's r and a perturbation scale.
// Each kernel this CPU runs (AVX-512's 8 lanes, AVX2's 4), chosen with --lanes.
namespace {

fs::path simulator_in(const fs::path& dir) {
  for (const auto& e : fs::directory_iterator(dir / "code"))
    if (e.path().filename().string().rfind("sim-", 0) == 0) return e.path();
  return {};
}

// sweep_samples.csv of two sweeps of the same samples, row by row, as the test above says
void expect_same_samples(const fs::path& lanes, const fs::path& scalar, long long samples) {
  std::ifstream a(lanes / "sweep_samples.csv"), b(scalar / "sweep_samples.csv");
  std::string la, lb;
  std::getline(a, la);
  std::getline(b, lb);
  ASSERT_EQ(la, lb);
  const std::vector<std::string> head = split(la);
  long long rows = 0, inexact = 0;
  while (std::getline(a, la) && std::getline(b, lb)) {
    const auto x = split(la), y = split(lb);
    ASSERT_EQ(x.size(), head.size());
    ASSERT_EQ(y.size(), head.size());
    for (size_t j = 0; j < head.size(); ++j) {
      const std::string& h = head[j];
      if (h == "final_norm") {
        EXPECT_NEAR(std::stod(x[j]), std::stod(y[j]), 1e-9) << la;
      } else if (h == "control_effort" || h == "max_abs_input" || h == "chattering") {
        EXPECT_NEAR(std::stod(x[j]), std::stod(y[j]), 1e-9 * (1 + std::abs(std::stod(y[j])))) << h << ": " << la;
      } else {
        EXPECT_EQ(x[j], y[j]) << h << ": " << la;  // index, start, draws, outcome, times, steps
      }
      inexact += x[j] != y[j];
    }
    ++rows;
  }
  EXPECT_EQ(rows, samples);
  EXPECT_FALSE(std::getline(b, lb)) << "as many rows";
  // the lanes really computed something else than the scalar run, by ulps
  EXPECT_GT(inexact, 0);
}

}  // namespace

TEST(SweepCli, LanesGiveTheScalarSweepsOutcomes) {
  for (const char* spec : {"examples/four_wheel_car.yaml", "tests/sweep/wheel_model_error.yaml"}) {
    SCOPED_TRACE(spec);
    Folder lanes("lanes"), scalar("scalar"), narrow("narrow");
    auto r = test::run_nhgen(fmt::format("sweep '{}' --samples 45 --threads 2 --out '{}' --quiet",
                                         test::source_path(spec), lanes.path.string()));
    ASSERT_EQ(r.status, 0) << r.err;
    if (r.out.find(" lanes (") == std::string::npos) GTEST_SKIP() << "no lanes here (CPU or SLEEF): " << r.out;
    const fs::path sim = simulator_in(lanes.path);
    ASSERT_FALSE(sim.empty());
    r = run_shell(fmt::format("'{}' sweep --samples 45 --threads 1 --no-lanes --no-progress --out '{}'", sim.string(),
                              scalar.path.string()));
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out.find(" lanes ("), std::string::npos) << r.out;
    expect_same_samples(lanes.path, scalar.path, 45);
    // the 4 lanes of AVX2, where the CPU has them besides AVX-512's 8
    r = run_shell(fmt::format("'{}' sweep --samples 45 --threads 2 --lanes avx2 --no-progress --out '{}'", sim.string(),
                              narrow.path.string()));
    if (r.status == 2 && r.err.find("lanes on this CPU are") != std::string::npos) continue;
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("x 4 lanes (AVX2)"), std::string::npos) << r.out;
    expect_same_samples(narrow.path, scalar.path, 45);
  }
}

// --lanes names a kernel the simulator has, else one line and exit 2.
TEST(SweepCli, LanesThatAreNotThereAreRefused) {
  Folder run("norun"), out("noout");
  auto r = test::run_nhgen(fmt::format("run '{}' --out '{}' --quiet", test::source_path("tests/report/unicycle_wheel.yaml"),
                                       run.path.string()));
  ASSERT_EQ(r.status, 0) << r.err;
  const fs::path sim = simulator_in(run.path);  // `nhgen run`'s: built without lanes
  ASSERT_FALSE(sim.empty());
  r = run_shell(fmt::format("'{}' sweep --samples 8 --lanes avx512 --no-progress --out '{}'", sim.string(),
                            out.path.string()));
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.err.find("--lanes avx512: this simulator has no SIMD lanes"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out.path / "sweep.json"));
  r = run_shell(fmt::format("'{}' sweep --samples 8 --lanes sse --no-progress --out '{}'", sim.string(),
                            out.path.string()));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--lanes expects auto, avx512, avx2 or off, got 'sse'"), std::string::npos) << r.err;
  r = run_shell(fmt::format("'{}' sweep --samples 8 --lanes off --no-progress --out '{}'", sim.string(),
                            out.path.string()));
  EXPECT_EQ(r.status, 0) << r.err;
}

}  // namespace nhgen
