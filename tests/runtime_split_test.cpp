// The runtime split (docs/simulation.md, "Runtime"): runtime/nhgen/ holds only
// what emitted code includes, standard library only, each header compiling
// alone; a spec's compile compiles only its emitted files and those headers,
// and links the precompiled simulator application (runtime/simulator/,
// libnhgen_simulator.a), whose bytes are part of the compile cache key; the
// emitted CMakeLists.txt still builds a working simulator standalone.
#include <gtest/gtest.h>
#include <unistd.h>

#include <fmt/format.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "build/install_layout.h"
#include "build/output_folder.h"
#include "build/simulator_build.h"
#include "test_support.h"

namespace fs = std::filesystem;

namespace nhgen {
namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct TempDir {
  fs::path path;
  TempDir() {
    char tmpl[] = "/tmp/nhgen_split_XXXXXX";
    path = mkdtemp(tmpl);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

int shell(const std::string& cmd) {
  test::forbid_in_unit_tier("a compiler (" + cmd.substr(0, 40) + ")");
  return std::system(cmd.c_str());
}

// The files a make-style dependency file names (after "target:"), one per entry.
std::vector<std::string> dependencies(const fs::path& dep_file) {
  std::string text = slurp(dep_file);
  text = std::regex_replace(text, std::regex("\\\\\n"), " ");
  const auto colon = text.find(": ");
  std::istringstream words(colon == std::string::npos ? "" : text.substr(colon + 2));
  std::vector<std::string> deps;
  for (std::string w; words >> w;) deps.push_back(fs::weakly_canonical(w).string());
  return deps;
}

// The C++17 standard library headers (the C++ names; the C library as <c...>).
const std::set<std::string> kStandardHeaders = {
    "algorithm", "any", "array", "atomic", "bitset", "cassert", "cctype", "cerrno", "cfenv", "cfloat",
    "charconv", "chrono", "cinttypes", "climits", "clocale", "cmath", "complex", "condition_variable",
    "csetjmp", "csignal", "cstdarg", "cstddef", "cstdint", "cstdio", "cstdlib", "cstring", "ctime", "cuchar",
    "cwchar", "cwctype", "deque", "exception", "execution", "filesystem", "forward_list", "fstream",
    "functional", "future", "initializer_list", "iomanip", "ios", "iosfwd", "iostream", "istream", "iterator",
    "limits", "list", "locale", "map", "memory", "memory_resource", "mutex", "new", "numeric", "optional",
    "ostream", "queue", "random", "ratio", "regex", "scoped_allocator", "set", "shared_mutex", "sstream",
    "stack", "stdexcept", "streambuf", "string", "string_view", "system_error", "thread", "tuple",
    "type_traits", "typeindex", "typeinfo", "unordered_map", "unordered_set", "utility", "valarray",
    "variant", "vector"};
// What the closed loop has no use for: streams, threads, files (the application's, in the library).
const std::set<std::string> kApplicationHeaders = {"iostream", "fstream", "sstream", "istream", "ostream",
                                                   "thread", "mutex", "future", "filesystem", "regex"};

}  // namespace

TEST(RuntimeSplit, HeadersIncludeOnlyTheStandardLibraryAndEachCompilesAlone) {
  const fs::path runtime = test::source_path("runtime");
  std::vector<fs::path> headers;
  for (const auto& e : fs::directory_iterator(runtime / "nhgen")) headers.push_back(e.path());
  std::sort(headers.begin(), headers.end());
  ASSERT_GE(headers.size(), 8u);
  const std::regex include_line("^\\s*#\\s*include\\s*([<\"])([^>\"]+)[>\"]");
  TempDir d;
  for (const fs::path& h : headers) {
    const std::string name = h.filename().string();
    EXPECT_EQ(h.extension(), ".hpp") << name << ": runtime/nhgen/ holds headers only";
    // the direct includes: the standard library, or another header of runtime/nhgen/
    std::istringstream lines(slurp(h));
    for (std::string line; std::getline(lines, line);) {
      std::smatch m;
      if (!std::regex_search(line, m, include_line)) continue;
      const std::string inc = m[2];
      if (m[1] == "<") {
        EXPECT_TRUE(kStandardHeaders.count(inc)) << name << " includes <" << inc << ">: not the standard library";
        EXPECT_FALSE(kApplicationHeaders.count(inc)) << name << " includes <" << inc << ">: the application's";
      } else {
        EXPECT_EQ(inc.rfind("nhgen/", 0), 0u) << name << " includes \"" << inc << "\"";
        EXPECT_TRUE(fs::exists(runtime / inc)) << name << " includes \"" << inc << "\"";
      }
    }
    // alone, under the strict flags, with nothing on the include path but runtime/
    const fs::path tu = d.path / (h.stem().string() + ".cpp"), dep = d.path / (h.stem().string() + ".d");
    std::ofstream(tu) << "#include \"nhgen/" << name << "\"\n";
    const fs::path log = d.path / (h.stem().string() + ".log");
    const std::string cmd = fmt::format(
        "c++ -std=c++17 -Wall -Wextra -Werror -pedantic -I{} -c {} -o {} -MD -MF {} > {} 2>&1", runtime.string(),
        tu.string(), (d.path / (h.stem().string() + ".o")).string(), dep.string(), log.string());
    ASSERT_EQ(shell(cmd), 0) << name << " does not compile alone:\n" << slurp(log).substr(0, 4000);
    for (const std::string& f : dependencies(dep)) {
      const std::string file = fs::path(f).filename().string();
      EXPECT_FALSE(kApplicationHeaders.count(file)) << name << " brings in " << f;
      EXPECT_EQ(f.find("boost"), std::string::npos) << name << " brings in " << f;
      EXPECT_EQ(f.find("eigen"), std::string::npos) << name << " brings in " << f;
    }
  }
}

TEST(RuntimeSplit, EmittedCodeCompilesOnlyItselfAndRuntimeNhgen) {
  // the compile `nhgen run` makes (rk4: -DNHGEN_NO_ODEINT) of the checked-in
  // car (a law of expressions) and hopping robot (the run-time planner), and
  // the one `nhgen sweep` makes (-DNHGEN_LANES: the SIMD lanes)
  const fs::path runtime = fs::weakly_canonical(test::source_path("runtime"));
  std::set<std::string> used;
  for (const std::string lanes : {"", " -DNHGEN_LANES"})
  for (const char* name : {"four_wheel_car", "hopping_robot"}) {
    const fs::path code = fs::weakly_canonical(test::source_path(std::string("generated/") + name));
    TempDir d;
    const fs::path dep = d.path / "main.d", log = d.path / "log";
    std::string cmd = "c++" + lanes;
    for (const std::string& f : simulator_flags(false)) cmd += " " + f;
    cmd += fmt::format(" -I{} -I{} -M -MF {} {} > {} 2>&1", code.string(), runtime.string(), dep.string(),
                       (code / "main.cpp").string(), log.string());
    ASSERT_EQ(shell(cmd), 0) << slurp(log);
    const std::string source = fs::weakly_canonical(test::source_path(".")).string() + "/";
    for (const std::string& f : dependencies(dep)) {
      const std::string file = fs::path(f).filename().string();
      EXPECT_FALSE(kApplicationHeaders.count(file)) << name << "'s main.cpp brings in " << f;
      if (f.rfind(source, 0) != 0) continue;  // the standard library
      const fs::path parent = fs::path(f).parent_path();
      EXPECT_TRUE(parent == code || parent == runtime / "nhgen") << name << "'s main.cpp compiles " << f;
      if (parent == runtime / "nhgen") used.insert(file);
    }
  }
  // and runtime/nhgen/ holds nothing else
  for (const auto& e : fs::directory_iterator(runtime / "nhgen"))
    EXPECT_TRUE(used.count(e.path().filename().string()))
        << "runtime/nhgen/" << e.path().filename().string() << " is not included by emitted code";
}

TEST(RuntimeSplit, CacheKeyHasTheLibrarysBytes) {
  TempDir d;
  const fs::path lib = d.path / "libnhgen_simulator.a";
  const std::vector<std::string> cxx = {"c++"}, flags = simulator_flags(false);
  const std::vector<EmittedFile> files = {{"main.cpp", "int main() {}\n"}};
  const fs::path runtime = test::source_path("runtime");
  EXPECT_THROW(simulator_name(cxx, flags, runtime, lib, files), std::runtime_error);  // missing
  write_file(lib, "one build");
  const std::string a = simulator_name(cxx, flags, runtime, lib, files);
  EXPECT_EQ(simulator_name(cxx, flags, runtime, lib, files), a);
  write_file(lib, "another build");
  EXPECT_NE(simulator_name(cxx, flags, runtime, lib, files), a);
  EXPECT_NE(simulator_name(cxx, simulator_flags(true), runtime, lib, files),
            simulator_name(cxx, flags, runtime, lib, files));
}

TEST(RuntimeSplit, LibraryIsFound) {
  // the test binary is not beside build/lib/nhgen: the build-tree fallback, the archive nhgen was built with
  const fs::path lib = simulator_library();
  EXPECT_EQ(lib.filename(), "libnhgen_simulator.a");
  EXPECT_TRUE(fs::is_regular_file(lib)) << lib;
  EXPECT_TRUE(fs::exists(runtime_include_dir() / "nhgen" / "simulator.hpp"));
  EXPECT_TRUE(fs::exists(runtime_include_dir() / "simulator" / "CMakeLists.txt"));
}

TEST(RuntimeSplit, StandaloneCMakeProjectBuildsTheSimulator) {
  // What a user does with the emitted folder: cmake on it (its CMakeLists.txt compiles the
  // simulator application's sources too), then the same numbers as `nhgen run` of that code.
  // (The code of that very run: nhgen's term order may differ between runs, and with it the
  // last bits; that is issue 10's determinism work, not this test's.)
  TempDir d;
  const fs::path run = d.path / "run", build = d.path / "build";
  auto r = test::run_nhgen(fmt::format("run {} --out {} --quiet", test::example("four_wheel_car"), run.string()));
  ASSERT_EQ(r.status, 0) << r.err;
  const fs::path log = d.path / "cmake.log";
  const std::string cmd = fmt::format(
      "cmake -S {} -B {} -DCMAKE_BUILD_TYPE=Release > {} 2>&1 && cmake --build {} -j2 >> {} 2>&1",
      (run / "code").string(), build.string(), log.string(), build.string(), log.string());
  ASSERT_EQ(shell(cmd), 0) << slurp(log).substr(0, 8000);
  const fs::path sim = build / "sim";
  ASSERT_TRUE(fs::exists(sim));
  ASSERT_EQ(shell(fmt::format("{} run --out {} > /dev/null", sim.string(), (d.path / "cm").string())), 0);
  ASSERT_EQ(shell(fmt::format("{} run --integrator adaptive --out {} > /dev/null", sim.string(),
                              (d.path / "cm_adaptive").string())),
            0);  // Boost.Odeint compiled in: the standalone build has both integrators
  EXPECT_EQ(slurp(d.path / "cm" / "summary.json"), slurp(run / "summary.json"));
  EXPECT_EQ(slurp(d.path / "cm" / "run_0.csv"), slurp(run / "run_0.csv"));
  EXPECT_NE(slurp(d.path / "cm_adaptive" / "summary.json").find("\"integrator\": \"adaptive\""), std::string::npos);
  // the cluster recipe (docs/sweeps.md): where MPI is installed the project builds sim_mpi too,
  // and mpirun on it writes what one process writes
  if (shell("command -v mpirun > /dev/null 2>&1") != 0) return;
  const fs::path mpi = build / "sim_mpi";
  ASSERT_TRUE(fs::exists(mpi)) << "MPI is installed but the standalone project built no sim_mpi";
  ASSERT_EQ(shell(fmt::format("{} sweep --out {} --samples 40 --threads 2 --no-progress > /dev/null", sim.string(),
                              (d.path / "one").string())),
            0);
  ASSERT_EQ(shell(fmt::format("mpirun --oversubscribe {} -n 2 {} sweep --out {} --samples 40 --threads 1 --no-progress > {} 2>&1",
                              ::geteuid() == 0 ? "--allow-run-as-root" : "", mpi.string(), (d.path / "two").string(),
                              (d.path / "mpi.log").string())),
            0)
      << slurp(d.path / "mpi.log");
  EXPECT_NE(slurp(d.path / "mpi.log").find("2 ranks x 1 threads"), std::string::npos) << slurp(d.path / "mpi.log");
  EXPECT_EQ(slurp(d.path / "one" / "sweep.json"), slurp(d.path / "two" / "sweep.json"));
  EXPECT_EQ(slurp(d.path / "one" / "sweep_samples.csv"), slurp(d.path / "two" / "sweep_samples.csv"));
}

// runtime/pch/nhgen_std.hpp, precompiled by nhgen's build for `nhgen run`'s
// compiles, holds every standard header emitted code and runtime/nhgen/ include
// (a header it lacked would still be parsed per spec; one more costs nothing).
TEST(RuntimeSplit, PrecompiledHeaderHasEveryStandardHeaderOfEmittedCode) {
  const std::regex include_re("#include <([a-z_]+)>");
  auto includes = [&](const std::string& text) {
    std::set<std::string> s;
    for (std::sregex_iterator it(text.begin(), text.end(), include_re), end; it != end; ++it) s.insert((*it)[1]);
    return s;
  };
  const std::set<std::string> pch = includes(slurp(test::source_path("runtime/pch/nhgen_std.hpp")));
  std::vector<fs::path> sources;
  for (const auto& e : fs::directory_iterator(test::source_path("runtime/nhgen"))) sources.push_back(e.path());
  for (const auto& e : fs::directory_iterator(test::source_path("templates")))
    if (e.path().extension() == ".mustache" && e.path().filename().string().find("hpp") != std::string::npos)
      sources.push_back(e.path());
  sources.push_back(test::source_path("templates/sim_main.cpp.mustache"));
  for (const fs::path& f : sources)
    for (const std::string& h : includes(slurp(f)))
      EXPECT_TRUE(pch.count(h)) << f.filename().string() << " includes <" << h << ">, runtime/pch/nhgen_std.hpp does not";
}

// The precompiled header is used only by the compile it was made for.
TEST(RuntimeSplit, PrecompiledHeaderOnlyForItsCompilerAndFlags) {
  TempDir d;
  const std::vector<std::string> flags = simulator_flags(false);
  std::string recorded;
  for (const std::string& f : flags)
    if (f != "-DNHGEN_NO_ODEINT") recorded += (recorded.empty() ? "" : " ") + f;
  // a compiler found on PATH: sh stands in for it (only its real path is compared)
  const fs::path sh = fs::canonical("/bin/sh");
  auto record = [&](const std::string& compiler, const std::string& fl) {
    std::ofstream(d.path / "compiler.txt") << compiler << "\n" << fl << "\n";
  };
  record(sh.string(), recorded);
  const std::vector<std::string> expected = {"-I", d.path.string(), "-include", "nhgen_std.hpp"};
  EXPECT_EQ(precompiled_std_flags({"sh"}, flags, d.path), expected);
  EXPECT_EQ(precompiled_std_flags({"/bin/sh"}, flags, d.path), expected);
  EXPECT_EQ(precompiled_std_flags({"sh"}, simulator_flags(true), d.path), expected);  // NHGEN_NO_ODEINT aside
  EXPECT_TRUE(precompiled_std_flags({"ccache", "sh"}, flags, d.path).empty());  // a launcher: not known
  EXPECT_TRUE(precompiled_std_flags({"no-such-compiler-here"}, flags, d.path).empty());
  EXPECT_TRUE(precompiled_std_flags({"sh"}, flags, fs::path()).empty());  // none was built
  record(sh.string(), recorded + " -O3");
  EXPECT_TRUE(precompiled_std_flags({"sh"}, flags, d.path).empty());  // other flags
  record("/usr/bin/another-compiler", recorded);
  EXPECT_TRUE(precompiled_std_flags({"sh"}, flags, d.path).empty());  // another compiler
}

// The link flags nhgen's build recorded are used only with the compiler they were tested with.
TEST(RuntimeSplit, RecordedLinkFlagsOnlyForTheirCompiler) {
  TempDir d;
  const fs::path sh = fs::canonical("/bin/sh");
  auto record = [&](const std::string& text) { std::ofstream(d.path / "compiler.txt") << text; };
  record(sh.string() + "\n-O2\n-fuse-ld=gold\n");
  EXPECT_EQ(recorded_link_flags({"sh"}, d.path), std::vector<std::string>{"-fuse-ld=gold"});
  EXPECT_EQ(recorded_link_flags({"/bin/sh"}, d.path), std::vector<std::string>{"-fuse-ld=gold"});
  EXPECT_TRUE(recorded_link_flags({"ccache", "sh"}, d.path).empty());  // a launcher: not known
  EXPECT_TRUE(recorded_link_flags({"no-such-compiler-here"}, d.path).empty());
  EXPECT_TRUE(recorded_link_flags({"sh"}, fs::path()).empty());  // none was built
  record("/usr/bin/another-compiler\n-O2\n-fuse-ld=gold\n");
  EXPECT_TRUE(recorded_link_flags({"sh"}, d.path).empty());  // another compiler
  record(sh.string() + "\n-O2\n");  // recorded by a build without the linker test
  EXPECT_TRUE(recorded_link_flags({"sh"}, d.path).empty());
  record(sh.string() + "\n-O2\n\n");  // the test link with gold failed
  EXPECT_TRUE(recorded_link_flags({"sh"}, d.path).empty());
}

}  // namespace nhgen
