#include "test_support.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <random>
#include <sstream>
#include <vector>
#include <sys/personality.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include "analysis/singular_set.h"
#include "eval/compiled_expr.h"

namespace nhgen::test {

std::string source_path(const std::string& relative) { return std::string(NHGEN_SOURCE_DIR) + "/" + relative; }
std::string example(const std::string& name) { return source_path("examples/" + name + ".yaml"); }

AnalysedSystem analyse_text(const std::string& yaml, const std::string& file_name) {
  const std::string path = ::testing::TempDir() + "nhgen_" + std::to_string(::getpid()) + "_" + file_name;
  std::ofstream(path) << yaml;
  struct Remove {
    std::string p;
    ~Remove() { std::remove(p.c_str()); }
  } remove{path};
  return analyse_system(path);
}

void forbid_in_unit_tier(const std::string& what) {
  const char* tier = std::getenv("NHGEN_TEST_TIER");
  if (tier && std::strcmp(tier, "unit") == 0)
    ADD_FAILURE() << "a unit-tier test runs " << what
                  << ": list it in NHGEN_INTEGRATION_TESTS (or NHGEN_SLOW_TESTS) in tests/CMakeLists.txt";
}

namespace {

// Paths of the shared libraries mapped into this process whose file name
// starts with `stem` (the test links what nhgen links).
std::string mapped_library(const std::string& stem) {
  std::ifstream maps("/proc/self/maps");
  std::string line;
  while (std::getline(maps, line)) {
    const size_t slash = line.find('/');
    if (slash == std::string::npos) continue;
    const std::string path = line.substr(slash);
    const std::string file = path.substr(path.rfind('/') + 1);
    if (file.compare(0, stem.size(), stem) == 0 && file.find(".so") != std::string::npos) return path;
  }
  return "";
}

CommandResult run_command(const std::string& prefix, const std::string& args) {
  forbid_in_unit_tier("nhgen (" + args.substr(0, 60) + ")");
  CommandResult r;
  char name[] = "/tmp/nhgen_test_stderr_XXXXXX";
  int fd = mkstemp(name);
  if (fd >= 0) close(fd);
  std::string err_file = name;
  std::string cmd = prefix + std::string(NHGEN_BINARY) + " " + args + " 2>" + err_file;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) {
    ADD_FAILURE() << "popen failed: " << cmd;
    std::remove(err_file.c_str());
    return r;
  }
  std::array<char, 4096> buf{};
  size_t k;
  while ((k = fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), k);
  int st = pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  std::ifstream e(err_file);
  std::stringstream ss;
  ss << e.rdbuf();
  r.err = ss.str();
  std::remove(err_file.c_str());
  return r;
}

}  // namespace

CommandResult run_nhgen(const std::string& args) { return run_command("", args); }

CommandResult run_nhgen_in_layout(int layout, const std::string& args) {
  if (layout == 0) return run_command("", args);
  // randomization back on for the children (a parent such as setarch -R or a
  // debugger may have turned it off; the layouts below differ either way)
  const int persona = personality(0xffffffff);
  if (persona != -1 && (persona & ADDR_NO_RANDOMIZE)) personality(persona & ~ADDR_NO_RANDOMIZE);
  // a sanitizer's runtime must stay first among the preloaded libraries
  std::string sanitizer;
  for (const char* stem : {"libasan", "libtsan", "libubsan", "liblsan"})
    if (sanitizer.empty()) sanitizer = mapped_library(stem);
  const std::string cln = mapped_library("libcln"), ginac = mapped_library("libginac");
  std::vector<std::string> preload;
  if (layout == 2) preload = {cln};
  if (layout == 3) preload = {cln, ginac};
  std::string list = sanitizer;
  for (const std::string& lib : preload)
    if (!lib.empty()) list += (list.empty() ? "" : ":") + lib;
  const std::string pad(static_cast<size_t>(layout) * 3001, 'x');
  std::string prefix = "env NHGEN_TEST_LAYOUT_PAD=" + pad + " ";
  if (!preload.empty() && list != sanitizer) prefix += "LD_PRELOAD=" + list + " ";
  return run_command(prefix, args);
}

std::vector<VectorField> generator_fields(const Spec& sys) {
  std::vector<VectorField> v;
  if (sys.has_drift()) v.push_back(sys.drift);
  for (const auto& g : sys.input_fields) v.push_back(g);
  return v;
}

std::vector<double> evaluate(const VectorField& f, const Spec& sys, const std::vector<double>& x) {
  std::vector<GiNaC::ex> e;
  for (const auto& c : f) e.push_back(c.subs(sys.parameter_values()));
  CompiledExprs c(e, sys.state);
  std::vector<double> out(f.size());
  c.eval(x.data(), out.data());
  return out;
}

std::vector<double> bracket_by_differences(const VectorField& f, const VectorField& g, const Spec& sys,
                                           const std::vector<double>& x) {
  const size_t n = sys.n();
  const double h = 1e-5;
  std::vector<double> fx = evaluate(f, sys, x), gx = evaluate(g, sys, x), out(n, 0.0);
  // (Dg f - Df g)_i = sum_j dg_i/dx_j f_j - df_i/dx_j g_j
  for (size_t j = 0; j < n; ++j) {
    std::vector<double> xp = x, xm = x;
    xp[j] += h;
    xm[j] -= h;
    std::vector<double> gp = evaluate(g, sys, xp), gm = evaluate(g, sys, xm);
    std::vector<double> fp = evaluate(f, sys, xp), fm = evaluate(f, sys, xm);
    for (size_t i = 0; i < n; ++i) out[i] += (gp[i] - gm[i]) / (2 * h) * fx[j] - (fp[i] - fm[i]) / (2 * h) * gx[j];
  }
  return out;
}

std::vector<double> random_point_in_domain(const Spec& sys, unsigned seed) {
  std::mt19937 rng(seed);
  auto box = domain_box(sys);
  std::vector<double> x(sys.n());
  for (size_t i = 0; i < sys.n(); ++i) {
    double lo = std::isfinite(box[i].first) ? box[i].first : -1.5;
    double hi = std::isfinite(box[i].second) ? box[i].second : 1.5;
    double w = hi - lo;
    x[i] = std::uniform_real_distribution<double>(lo + 0.1 * w, hi - 0.1 * w)(rng);
  }
  return x;
}

}  // namespace nhgen::test
