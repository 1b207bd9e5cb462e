// Any name a spec accepts compiles in the emitted code: every C++17 keyword and
// alternative token, std, the runtime's and the templates' own names (plant,
// model, x, u, dx, r, m, f, t0, tmp0, nl_, ...) and macro names, as parameters,
// states, inputs and system names. The car is generated through the CLI under
// those names, every unit is compiled in one translation unit with the strict
// flags (-Wall -Wextra -Wshadow -Wconversion -Werror -pedantic; by GCC, and by
// Clang too where it is installed), and the
// renamed plants, transforms and controllers give the original car's numbers
// at random points: the mangling is consistent, not just syntax
// (templates/README.md, "Names in the emitted code").
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <future>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "emit/cpp_printer.h"
#include "emit/units.h"
#include "test_support.h"

namespace nhgen {
namespace {

namespace fs = std::filesystem;

// C++17 [lex.key] and [lex.digraph]: every keyword and alternative token.
const std::vector<std::string> kKeywords = {
    "alignas",  "alignof",   "asm",          "auto",     "bool",          "break",     "case",         "catch",
    "char",     "char16_t",  "char32_t",     "class",    "const",         "constexpr", "const_cast",   "continue",
    "decltype", "default",   "delete",       "do",       "double",        "dynamic_cast", "else",      "enum",
    "explicit", "export",    "extern",       "false",    "float",         "for",       "friend",       "goto",
    "if",       "inline",    "int",          "long",     "mutable",       "namespace", "new",          "noexcept",
    "nullptr",  "operator",  "private",      "protected", "public",       "register",  "reinterpret_cast", "return",
    "short",    "signed",    "sizeof",       "static",   "static_assert", "static_cast", "struct",     "switch",
    "template", "this",      "thread_local", "throw",    "true",          "try",       "typedef",      "typeid",
    "typename", "union",     "unsigned",     "using",    "virtual",       "void",      "volatile",     "wchar_t",
    "while",
    // alternative tokens
    "and", "and_eq", "bitand", "bitor", "compl", "not", "not_eq", "or", "or_eq", "xor", "xor_eq",
    // later keywords, so the code stays valid under newer standards
    "char8_t", "concept", "consteval", "constinit", "co_await", "co_return", "co_yield", "requires"};

// Names emitted code, the templates, the runtime or the standard headers use
// themselves (the car's own x, y, theta, phi, u1, u2, l are tested as states,
// inputs and parameter in the renamed cars below; t is the spec's time, which
// the spec reserves).
const std::vector<std::string> kOwnNames = {
    // namespaces, structs and members of emitted code and the runtime
    "std", "nhgen", "nhgen_gen", "plant", "model", "meta", "transform", "controller", "main", "rhs", "in_domain",
    "singular_margin", "to_chained", "chained_inputs", "physical_inputs", "reset", "step", "mode", "monitors",
    "internal", "common", "transition", "ni", "nl", "nd", "nx", "nu", "nz", "nmon", "nmodes", "dt", "t_final",
    "system", "method", "state_names", "success_radius", "singular_threshold", "internal_", "latched_", "defs_",
    "mon_", "mode_", "sim_main", "SimConfig", "Model", "config", "CompiledModel", "compiled_model", "model_info",
    "simulate_adaptive_from", "solve_dense", "sgn", "sat", "max2", "min2",
    // locals and parameters of the templates and the bodies
    "r", "m", "u", "dx", "f", "k", "g", "z", "v", "i", "hop", "nl_", "x0", "t0", "M0", "b0", "M1", "b1", "in", "out",
    // temps, old and new shapes, and the shapes of mangled names
    "tmp", "tmp0", "tmp1", "tmp12", "t1", "t_2", "x_2", "r0", "c0", "l0", "q0", "s_x", "g_t0", "s_l", "g_z1",
    // what emitted code calls, and macros of the standard headers and GNU modes
    "fabs", "fmin", "pow", "infinity", "numeric_limits", "array", "errno", "assert", "stdin", "stdout", "stderr",
    "math_errhandling", "offsetof", "linux", "unix", "i386", "NAN", "INFINITY", "HUGE_VAL", "EOF", "NULL", "M_PI",
    "M_E", "EXIT_SUCCESS", "RAND_MAX", "NDEBUG",
    // names the synthesis gives the law's values
    "c", "s", "w", "dir", "tau", "tk", "x1k", "rhok", "c1_1", "xi1_1", "lambda", "Delta1", "v1", "z1", "w1",
    // underscores the spec allows (s__Z: reserved by the standard, accepted by compilers; no implementation
    // name begins with s_)
    "_Z", "__x", "a__b", "b_"};

struct Car {
  std::string system = "four_wheel_car";
  std::string x = "x", y = "y", theta = "theta", phi = "phi", u1 = "u1", u2 = "u2", l = "l";
  std::vector<std::string> extra;  // parameters, all 1, multiplying phi': the same numbers
  std::string method;              // --method; empty: the default
};

std::string quoted(const std::string& s) { return "\"" + s + "\""; }

// The four-wheel car of examples/four_wheel_car.yaml under other names.
std::string car_spec(const Car& c) {
  std::string params = quoted(c.l) + ": 1.0";
  std::string product;
  for (const std::string& p : c.extra) {
    params += ", " + quoted(p) + ": 1.0";
    product += "*" + p;
  }
  return fmt::format(R"(name: {sys}
order: 1
states: [{x}, {y}, {th}, {ph}]
inputs: [{u1}, {u2}]
parameters: {{{params}}}
dynamics:
  {x}: cos({thn})*{u1n}
  {y}: sin({thn})*{u1n}
  {th}: tan({phn})/{ln}*{u1n}
  {ph}: {u2n}{product}
domain:
  {th}: [-pi/2, pi/2]
  {ph}: [-pi/2, pi/2]
chained_form:
  generator: {x}
  chains: [{y}]
simulation:
  t_final: 20
  step: 1e-3
  initial_conditions:
    - [1, -2, pi/6, -pi/4]
  success_radius: 1e-2
  sweep:
    samples: 10
    seed: 1
    box: {{{x}: [-2, 2], {y}: [-2, 2], {th}: [-1, 1], {ph}: [-1, 1]}}
)",
                     fmt::arg("sys", c.system), fmt::arg("x", quoted(c.x)), fmt::arg("y", quoted(c.y)),
                     fmt::arg("th", quoted(c.theta)), fmt::arg("ph", quoted(c.phi)), fmt::arg("u1", quoted(c.u1)),
                     fmt::arg("u2", quoted(c.u2)), fmt::arg("params", params), fmt::arg("thn", c.theta),
                     fmt::arg("phn", c.phi), fmt::arg("u1n", c.u1), fmt::arg("u2n", c.u2), fmt::arg("ln", c.l),
                     fmt::arg("product", product));
}

// The cars: the original, one with every keyword and own name as a parameter,
// and renamed ones whose states, inputs, parameter and system are such names.
std::vector<Car> cars() {
  std::vector<Car> v;
  v.push_back(Car{});
  Car all;
  all.system = "int";
  all.extra = kKeywords;
  all.extra.insert(all.extra.end(), kOwnNames.begin(), kOwnNames.end());
  v.push_back(all);
  Car puol = all;  // a law with latched values and solves
  puol.system = "delete";
  puol.method = "puol";
  v.push_back(puol);
  auto renamed = [&](const std::string& sys, std::vector<std::string> n) {
    Car c;
    c.system = sys;
    c.x = n[0], c.y = n[1], c.theta = n[2], c.phi = n[3], c.u1 = n[4], c.u2 = n[5], c.l = n[6];
    v.push_back(c);
  };
  renamed("std", {"int", "new", "not", "main", "r", "m", "plant"});
  renamed("new", {"u", "dx", "f", "t0", "x", "model", "z"});
  renamed("plant", {"tmp0", "g", "nl_", "hop", "v", "k", "M0"});
  renamed("model", {"s_x", "g_t0", "x0", "r", "u", "tmp1", "m"});
  renamed("nhgen", {"meta", "controller", "transform", "mode_", "defs_", "latched_", "internal_"});
  renamed("nhgen_gen", {"and", "or", "xor", "bitand", "compl", "not_eq", "true"});
  renamed("main", {"errno", "stdin", "linux", "unix", "assert", "i", "tmp"});
  renamed("and", {"class", "struct", "return", "this", "operator", "template", "auto"});
  renamed("meta", {"x", "y", "theta", "phi", "u", "dx", "f"});
  renamed("controller", {"c", "s", "w", "tau", "v1", "z1", "t0"});
  renamed("transform", {"x", "y", "theta", "phi", "u1", "u2", "l"});
  renamed("linux", {"x", "y", "theta", "phi", "u1", "u2", "l"});
  renamed("errno", {"x", "y", "theta", "phi", "u1", "u2", "l"});
  renamed("x", {"y", "x", "theta", "phi", "u1", "u2", "l"});
  return v;
}

struct Dir {
  fs::path path = fs::temp_directory_path() / ("nhgen_names_" + std::to_string(::getpid()));
  Dir() {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~Dir() { fs::remove_all(path); }
};

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

constexpr const char* kStrict = "-std=c++17 -Wall -Wextra -Wshadow -Wconversion -Werror -pedantic";

TEST(EmitNames, AnySpecNameCompilesAndKeepsTheNumbers) {
  Dir dir;
  const std::vector<Car> all = cars();
  // one driver: every system's plant, transform and controller at the same
  // random points, one line per system and point
  std::string includes, calls;
  // the generations run at once (each is a process of its own)
  std::vector<std::future<test::CommandResult>> generated;
  for (const Car& c : all) {
    const fs::path spec = dir.path / (c.system + ".yaml"), out = dir.path / c.system;
    std::ofstream(spec) << car_spec(c);
    generated.push_back(std::async(std::launch::async, test::run_nhgen,
                                   "generate " + spec.string() + " -o " + out.string() + " --runtime-dir " +
                                       test::source_path("runtime") + (c.method.empty() ? "" : " --method " + c.method)));
  }
  for (size_t k = 0; k < all.size(); ++k) {
    const Car& c = all[k];
    const fs::path out = dir.path / c.system;
    const test::CommandResult r = generated[k].get();
    ASSERT_EQ(r.status, 0) << c.system << ": " << r.err << "\n" << car_spec(c);
    // the names users read stay the spec's
    const std::string meta = read(out / "meta.hpp");
    EXPECT_NE(meta.find("system = \"" + c.system + "\""), std::string::npos) << meta;
    EXPECT_NE(meta.find("state_names{ \"" + c.x + "\", \"" + c.y + "\", \"" + c.theta + "\", \"" + c.phi + "\", }"),
              std::string::npos)
        << meta;
    const std::string ns = "nhgen_gen::" + system_namespace(c.system);
    EXPECT_EQ(system_namespace(c.system) != c.system, is_reserved_identifier(c.system)) << c.system;
    includes += fmt::format("#include \"{}/model.hpp\"\n", c.system);
    calls += fmt::format(
        "    {{\n"
        "      using M = {0}::model;\n"
        "      static_assert(M::meta::nx == 4 && M::meta::nu == 2 && M::meta::nz == 4);\n"
        "      M::plant::rhs(t, x, u, dx);\n"
        "      M::transform::to_chained(x, z);\n"
        "      M::transform::chained_inputs(x, u, v);\n"
        "      M::transform::physical_inputs(x, v, w);\n"
        "      M::controller c;\n"
        "      c.reset(t, x);\n"
        "      c.step(t, x, uc);\n"
        "      print({1}, dx, z, v, w, uc, M::plant::singular_margin(x), M::plant::in_domain(x), c.mode());\n"
        "    }}\n",
        ns, k);
  }
  const std::string driver = includes + R"(#include <cstdio>
#include <random>

namespace {
void print(unsigned long k, const double* dx, const double* z, const double* v, const double* w, const double* uc,
           double margin, bool in, int mode) {
  std::printf("%lu", k);
  for (int i = 0; i < 4; ++i) std::printf(" %.17g", dx[i]);
  for (int i = 0; i < 4; ++i) std::printf(" %.17g", z[i]);
  for (int i = 0; i < 2; ++i) std::printf(" %.17g %.17g %.17g", v[i], w[i], uc[i]);
  std::printf(" %.17g %d %d\n", margin, in ? 1 : 0, mode);
}
}  // namespace

int main() {
  std::mt19937_64 rng(20250101);
  std::uniform_real_distribution<double> wide(-2.0, 2.0), angle(-1.2, 1.2), when(0.0, 10.0);
  for (int point = 0; point < 20; ++point) {
    const double x[4] = {wide(rng), wide(rng), angle(rng), angle(rng)};
    const double u[2] = {wide(rng), wide(rng)};
    const double t = when(rng);
    double dx[4], z[4], v[2], w[2], uc[2];
)" + calls + R"(  }
}
)";
  std::ofstream(dir.path / "driver.cpp") << driver;
  // the strict flags, all systems in one translation unit
  const std::string build = fmt::format("c++ {} -O0 -I{} -I{} {} -o {} > {} 2>&1", kStrict, dir.path.string(),
                                        test::source_path("runtime"), (dir.path / "driver.cpp").string(),
                                        (dir.path / "driver").string(), (dir.path / "build.log").string());
  // the simulator's main.cpp of a system named after a keyword, with the runtime's command line
  const std::string main_cpp = fmt::format("c++ {} -fsyntax-only -I{} -I{} {} > {} 2>&1", kStrict,
                                           (dir.path / "int").string(), test::source_path("runtime"),
                                           (dir.path / "int" / "main.cpp").string(), (dir.path / "main.log").string());
  auto main_status = std::async(std::launch::async, [&] { return std::system(main_cpp.c_str()); });
  // Clang's -Wconversion also has -Wsign-conversion, and it has -Wunused-private-field: where it is installed
  // (as clang++, or versioned only: Debian's clang-14 package, which .ci/run installs, has no clang++)
  const std::string clang = fmt::format(
      "cxx=$(command -v clang++ || command -v clang++-19 || command -v clang++-18 || command -v clang++-17 || "
      "command -v clang++-16 || command -v clang++-15 || command -v clang++-14); "
      "if [ -n \"$cxx\" ]; then \"$cxx\" {} -fsyntax-only -I{} -I{} {} > {} 2>&1; "
      "else echo 'no clang++ found: the Clang check did not run' > {}; fi",
      kStrict, dir.path.string(), test::source_path("runtime"), (dir.path / "driver.cpp").string(),
      (dir.path / "clang.log").string(), (dir.path / "clang.log").string());
  auto clang_status = std::async(std::launch::async, [&] { return std::system(clang.c_str()); });
  const int build_status = std::system(build.c_str());
  EXPECT_EQ(main_status.get(), 0) << read(dir.path / "main.log").substr(0, 20000);
  EXPECT_EQ(clang_status.get(), 0) << read(dir.path / "clang.log").substr(0, 20000);
  if (read(dir.path / "clang.log").rfind("no clang++", 0) == 0) std::printf("[ note     ] %s", read(dir.path / "clang.log").c_str());
  ASSERT_EQ(build_status, 0) << read(dir.path / "build.log").substr(0, 20000);

  FILE* out = popen((dir.path / "driver").string().c_str(), "r");
  ASSERT_NE(out, nullptr);
  std::vector<double> reference;
  int lines = 0;
  char buf[8192];
  while (std::fgets(buf, sizeof buf, out)) {
    std::istringstream line(buf);
    unsigned long k = 0;
    line >> k;
    std::vector<double> got;
    for (double a; line >> a;) got.push_back(a);
    ASSERT_EQ(got.size(), 4u + 4u + 6u + 3u) << buf;
    if (k == 0) reference = got;
    ASSERT_EQ(reference.size(), got.size());
    const Car& c = all.at(k);
    // dx exactly as the car's up to rounding; the law (and its modes) also for
    // the default method; puol's is another law
    const size_t compared = c.method.empty() ? got.size() : 4u + 4u;
    for (size_t i = 0; i < compared; ++i) {
      const double tol = (i < 4 ? 1e-15 : 1e-12) * std::max(1.0, std::fabs(reference[i]));
      EXPECT_NEAR(got[i], reference[i], tol) << c.system << " value " << i << " at line " << lines;
    }
    ++lines;
  }
  pclose(out);
  EXPECT_EQ(lines, static_cast<int>(20 * all.size()));
}

}  // namespace
}  // namespace nhgen
