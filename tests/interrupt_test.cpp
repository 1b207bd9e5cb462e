// Interrupts, concurrent runs and the size of a run (issue 9): `nhgen run`
// stopped by SIGINT / SIGTERM sent to its pid alone exits 130 / 143 with one
// line, leaves no temporary file and no partial output folder, and leaves no
// child behind; two runs into one folder compile once; a run too long for the
// documented limit is refused at simulation.t_final; a long run's CSV is
// thinned to the documented number of rows.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <fmt/format.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <functional>
#include <optional>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "sim/simulation_plan.h"
#include "test_support.h"

namespace nhgen {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// A folder of its own per test: the spec copies and the output folders.
struct Scratch {
  fs::path root;
  explicit Scratch(const std::string& tag)
      : root(fs::temp_directory_path() / fmt::format("nhgen_interrupt_{}_{}", tag, ::getpid())) {
    fs::remove_all(root);
    fs::create_directories(root);
  }
  ~Scratch() { fs::remove_all(root); }
  // the car's spec with another t_final
  fs::path car_spec(const std::string& name, const std::string& t_final) const {
    std::string text = slurp(test::example("four_wheel_car"));
    const std::string from = "t_final: 20\n";
    const size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos);
    if (at != std::string::npos) text.replace(at, from.size(), "t_final: " + t_final + "\n");
    const fs::path p = root / name;
    std::ofstream(p) << text;
    return p;
  }
};

// Every path under root whose name has ".tmp" in it.
std::vector<std::string> temporaries(const fs::path& root) {
  std::vector<std::string> found;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(root, ec); it != fs::recursive_directory_iterator(); it.increment(ec))
    if (it->path().filename().string().find(".tmp") != std::string::npos) found.push_back(it->path().string());
  return found;
}

// nhgen started in the background, in a process group of its own (so that
// the test can clean up whatever is left), stdout and stderr to files.
struct Nhgen {
  pid_t pid = -1;
  fs::path out_file, err_file;
  int status = -1;  // after wait(): exit status, or 128 + signal

  Nhgen(const std::vector<std::string>& args, const fs::path& logs, const std::string& tag)
      : out_file(logs / (tag + ".out")), err_file(logs / (tag + ".err")) {
    test::forbid_in_unit_tier("nhgen");
    std::vector<std::string> argv = {NHGEN_BINARY};
    argv.insert(argv.end(), args.begin(), args.end());
    pid = ::fork();
    if (pid == 0) {
      ::setpgid(0, 0);
      int o = ::open(out_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      int e = ::open(err_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      ::dup2(o, 1);
      ::dup2(e, 2);
      int n = ::open("/dev/null", O_RDONLY);
      ::dup2(n, 0);
      std::vector<char*> a;
      for (auto& s : argv) a.push_back(s.data());
      a.push_back(nullptr);
      ::execv(a[0], a.data());
      ::_exit(127);
    }
    ::setpgid(pid, pid);
  }
  ~Nhgen() {
    if (pid > 0) {
      ::kill(-pid, SIGKILL);
      if (status < 0) ::waitpid(pid, nullptr, 0);
    }
  }
  // true when it ended within the time
  bool wait(double seconds) {
    const auto end = Clock::now() + std::chrono::duration<double>(seconds);
    while (Clock::now() < end) {
      int st = 0;
      const pid_t r = ::waitpid(pid, &st, WNOHANG);
      if (r == pid) {
        status = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
        return true;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    return false;
  }
  std::string err() const { return slurp(err_file); }
};

struct ProcInfo {
  pid_t pid = 0, ppid = 0, pgid = 0;
  std::string comm;
};

std::vector<ProcInfo> processes() {
  std::vector<ProcInfo> v;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator("/proc", ec)) {
    const std::string n = e.path().filename().string();
    if (n.find_first_not_of("0123456789") != std::string::npos) continue;
    const std::string stat = slurp(e.path() / "stat");
    const size_t open = stat.find('('), close = stat.rfind(')');
    if (open == std::string::npos || close == std::string::npos) continue;
    ProcInfo p;
    p.pid = std::stoi(n);
    p.comm = stat.substr(open + 1, close - open - 1);
    std::istringstream rest(stat.substr(close + 2));
    std::string state;
    rest >> state >> p.ppid >> p.pgid;
    v.push_back(p);
  }
  return v;
}

// The first child of `parent` whose name passes `want`, waited for up to `seconds`.
std::optional<ProcInfo> wait_for_child(pid_t parent, const std::function<bool(const std::string&)>& want,
                                       double seconds) {
  const auto end = Clock::now() + std::chrono::duration<double>(seconds);
  while (Clock::now() < end) {
    for (const auto& p : processes())
      if (p.ppid == parent && want(p.comm)) return p;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return std::nullopt;
}

bool group_gone(pid_t pgid) { return ::kill(-pgid, 0) != 0 && errno == ESRCH; }

bool is_simulator(const std::string& comm) { return comm.rfind("sim-", 0) == 0; }

// One interrupt of `nhgen run` while its simulator runs: the exit status, one
// line on stderr, no child left (the simulator's process group is gone).
void interrupt_mid_run(const fs::path& spec, const fs::path& out, const fs::path& logs, int sig, int expected,
                       const std::string& tag, const std::vector<std::string>& command = {"run"}) {
  std::vector<std::string> args = command;
  args.insert(args.begin() + 1, {spec.string(), "--out", out.string()});
  Nhgen n(args, logs, tag);
  const auto sim = wait_for_child(n.pid, is_simulator, 400);
  ASSERT_TRUE(sim) << "the simulator never started: " << n.err();
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // mid-run: it is writing its CSV
  ASSERT_EQ(::kill(n.pid, sig), 0);  // nhgen's pid alone, not its group
  ASSERT_TRUE(n.wait(60)) << "nhgen did not stop on signal " << sig << ": " << n.err();
  EXPECT_EQ(n.status, expected) << n.err();
  const std::string err = n.err();
  EXPECT_NE(err.find("nhgen: interrupted\n"), std::string::npos) << err;
  EXPECT_EQ(err.find("interrupted"), err.rfind("interrupted")) << "one line: " << err;
  EXPECT_EQ(err.find("internal error"), std::string::npos) << err;
  // the simulator (its own group) and nothing of nhgen's group is left
  EXPECT_NE(sim->pgid, n.pid) << "the simulator shares nhgen's process group";
  EXPECT_TRUE(group_gone(sim->pgid)) << "the simulator's group is still there";
  EXPECT_FALSE(fs::exists(fs::path("/proc") / std::to_string(sim->pid))) << "the simulator is still there";
  EXPECT_TRUE(group_gone(n.pid)) << "something of nhgen's group is still there";
  ::kill(-sim->pgid, SIGKILL);
}

// SIGINT, then SIGTERM, to nhgen's pid while the simulator of a long run
// writes: 130 / 143, no temporaries, no partial folder; and an interrupted run
// into a complete folder leaves that folder as it was.
TEST(Interrupt, SignalsMidRunLeaveNoPartialOutput) {
  Scratch s("midrun");
  const fs::path long_spec = s.car_spec("long.yaml", "5e4");  // 5e7 steps: tens of seconds
  const fs::path out = s.root / "out";
  {
    SCOPED_TRACE("SIGINT into a new folder");
    interrupt_mid_run(long_spec, out, s.root, SIGINT, 130, "int");
    EXPECT_FALSE(fs::exists(out)) << "a partial output folder";
    EXPECT_EQ(temporaries(s.root), std::vector<std::string>{});
  }
  {
    SCOPED_TRACE("SIGTERM into a new folder");
    interrupt_mid_run(long_spec, out, s.root, SIGTERM, 143, "term");
    EXPECT_FALSE(fs::exists(out)) << "a partial output folder";
    EXPECT_EQ(temporaries(s.root), std::vector<std::string>{});
  }
  {
    SCOPED_TRACE("SIGTERM into a complete folder");
    const fs::path short_spec = s.car_spec("short.yaml", "3");
    auto r = test::run_nhgen(fmt::format("run {} --out {} --quiet", short_spec.string(), out.string()));
    ASSERT_EQ(r.status, 0) << r.err;
    const std::string before = slurp(out / "summary.json"), law = slurp(out / "law.txt");
    ASSERT_TRUE(fs::exists(out / "run_0.svg"));
    interrupt_mid_run(long_spec, out, s.root, SIGTERM, 143, "term2");
    EXPECT_EQ(slurp(out / "summary.json"), before);
    EXPECT_EQ(slurp(out / "law.txt"), law);
    EXPECT_TRUE(fs::exists(out / "run_0.svg"));
    EXPECT_TRUE(fs::exists(out / "code" / "meta.hpp"));
    EXPECT_NE(slurp(out / "code" / "meta.hpp").find("t_final = 3"), std::string::npos) << "code/ of the long run";
    EXPECT_EQ(temporaries(s.root), std::vector<std::string>{});
  }
}

// A sweep (a simulator with worker threads) stops the same way.
TEST(Interrupt, SigintStopsASweep) {
  Scratch s("sweep");
  const fs::path spec = s.car_spec("car.yaml", "2000");  // 2e6 steps per sample, 10^4 samples
  const fs::path out = s.root / "out";
  interrupt_mid_run(spec, out, s.root, SIGINT, 130, "sweep", {"sweep", "--samples", "10000", "--threads", "2"});
  EXPECT_FALSE(fs::exists(out)) << "a partial output folder";
  EXPECT_EQ(temporaries(s.root), std::vector<std::string>{});
}

// SIGINT while the compiler runs: 130, the compiler's group gone, no partial
// binary in the cache, no output folder.
TEST(Interrupt, SigintDuringTheCompile) {
  Scratch s("compile");
  const fs::path spec = s.car_spec("car.yaml", "21");
  const fs::path out = s.root / "out";
  Nhgen n({"run", spec.string(), "--out", out.string()}, s.root, "compile");
  const auto cc = wait_for_child(n.pid, [](const std::string& c) { return !is_simulator(c); }, 300);
  ASSERT_TRUE(cc) << n.err();
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  ASSERT_EQ(::kill(n.pid, SIGINT), 0);
  ASSERT_TRUE(n.wait(60)) << n.err();
  EXPECT_EQ(n.status, 130) << n.err();
  EXPECT_NE(n.err().find("nhgen: interrupted\n"), std::string::npos) << n.err();
  EXPECT_TRUE(group_gone(cc->pgid)) << "the compiler's group (" << cc->comm << ") is still there";
  EXPECT_FALSE(fs::exists(out));
  EXPECT_EQ(temporaries(s.root), std::vector<std::string>{});
  for (const auto& e : fs::recursive_directory_iterator(s.root))
    EXPECT_NE(e.path().filename().string().rfind("sim-", 0), 0u) << "a simulator binary after the interrupt: " << e.path();
  // beside the spec only the logs of this test: no (empty) compile cache
  EXPECT_EQ(std::distance(fs::directory_iterator(s.root), fs::directory_iterator()), 3);
}

// Two runs into one folder at the same time: one compiles, the other waits and
// reuses its binary; both succeed and the folder is complete.
TEST(Interrupt, ConcurrentRunsCompileOnce) {
  Scratch s("concurrent");
  const fs::path spec = s.car_spec("car.yaml", "4");
  const fs::path out = s.root / "out";
  Nhgen a({"run", spec.string(), "--out", out.string()}, s.root, "a");
  Nhgen b({"run", spec.string(), "--out", out.string()}, s.root, "b");
  ASSERT_TRUE(a.wait(600)) << a.err();
  ASSERT_TRUE(b.wait(600)) << b.err();
  EXPECT_EQ(a.status, 0) << a.err();
  EXPECT_EQ(b.status, 0) << b.err();
  auto count = [](const std::string& text, const std::string& what) {
    size_t k = 0;
    for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++k;
    return k;
  };
  const std::string both = a.err() + b.err();
  EXPECT_EQ(count(both, "nhgen: compiling the simulator"), 1u) << both;
  EXPECT_EQ(count(both, "simulator up to date"), 1u) << both;
  for (const char* f : {"summary.json", "run_0.csv", "run_0.svg", "law.txt", "law.json", "code/main.cpp"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  EXPECT_EQ(temporaries(s.root), std::vector<std::string>{});
  // and a third run does not compile either
  auto r = test::run_nhgen(fmt::format("run {} --out {}", spec.string(), out.string()));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err.find("compiling"), std::string::npos) << r.err;
}

// t_final 1e7 at a 1 ms step (1e10 steps; the CSV grew to 1.5 GB in 100 s):
// refused as a spec error at simulation.t_final before anything is written.
TEST(Interrupt, TooLongARunIsASpecError) {
  Scratch s("toolong");
  const fs::path spec = s.car_spec("car.yaml", "1e7");
  const fs::path out = s.root / "out";
  Nhgen n({"run", spec.string(), "--out", out.string()}, s.root / "..", fmt::format("nhgen_toolong_{}", ::getpid()));
  ASSERT_TRUE(n.wait(60)) << "not refused: it runs";  // (the destructor ends it)
  test::CommandResult r{n.status, "", n.err()};
  fs::remove(n.err_file);
  fs::remove(n.out_file);
  EXPECT_EQ(r.status, 2) << r.err;
  // at the value of t_final (line 28 of the car's spec)
  EXPECT_NE(r.err.find("car.yaml:28:12: error: simulation.t_final: t_final / step = 1e+07 / 0.001 = 1e+10 "), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("1e+08"), std::string::npos) << "the limit: " << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(fs::exists(out));
  auto sw = test::run_nhgen(fmt::format("sweep {} --out {} --samples 2", spec.string(), out.string()));
  EXPECT_EQ(sw.status, 2) << sw.err;
  EXPECT_NE(sw.err.find("simulation.t_final"), std::string::npos) << sw.err;
  EXPECT_FALSE(fs::exists(out));
  // nothing beside the spec (no cache, no temporaries)
  EXPECT_EQ(std::distance(fs::directory_iterator(s.root), fs::directory_iterator()), 1);
}

// 200 s at 1 ms: 2e5 steps, logged one in 3 (summary.json says so), at most
// kMaxCsvRows rows, evenly spaced.
TEST(Interrupt, LongRunsGetAThinnedCsv) {
  Scratch s("thin");
  const fs::path spec = s.car_spec("car.yaml", "200");
  const fs::path out = s.root / "out";
  auto r = test::run_nhgen(fmt::format("run {} --out {} --quiet", spec.string(), out.string()));
  ASSERT_EQ(r.status, 0) << r.err;
  nlohmann::json j = nlohmann::json::parse(slurp(out / "summary.json"));
  EXPECT_EQ(j["log_stride"], 3);
  std::ifstream csv(out / "run_0.csv");
  std::string line;
  std::getline(csv, line);  // header
  long long rows = 0;
  std::vector<double> t;
  while (std::getline(csv, line)) {
    ++rows;
    if (t.size() < 3) t.push_back(std::strtod(line.c_str(), nullptr));
  }
  EXPECT_LE(rows, kMaxCsvRows);
  EXPECT_EQ(rows, 200000 / 3 + 1 + 1);  // k = 0, 3, ..., 199998 and the final sample
  ASSERT_EQ(t.size(), 3u);
  EXPECT_NEAR(t[1] - t[0], 0.003, 1e-12);
  EXPECT_NEAR(t[2] - t[1], 0.003, 1e-12);
  EXPECT_TRUE(fs::exists(out / "run_0.svg"));
  // nothing beside the folder once it is complete (the compile cache went with the commit)
  EXPECT_EQ(std::distance(fs::directory_iterator(s.root), fs::directory_iterator()), 2);
}

// An existing folder with something nhgen did not write is refused, untouched;
// one that nhgen wrote is replaced as a whole.
TEST(Interrupt, OutputFolderIsReplacedOnlyWhenItIsNhgens) {
  Scratch s("replace");
  const fs::path out = s.root / "gen";
  fs::create_directories(out);
  std::ofstream(out / "notes.txt") << "mine\n";
  auto r = test::run_nhgen(fmt::format("generate {} -o {}", test::example("four_wheel_car"), out.string()));
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("notes.txt"), std::string::npos) << r.err;
  EXPECT_EQ(slurp(out / "notes.txt"), "mine\n");
  EXPECT_EQ(std::distance(fs::directory_iterator(out), fs::directory_iterator()), 1);
  fs::remove(out / "notes.txt");
  r = test::run_nhgen(fmt::format("generate {} -o {}", test::example("four_wheel_car"), out.string()));
  ASSERT_EQ(r.status, 0) << r.err;
  std::ofstream(out / "meta.hpp") << "stale\n";
  std::ofstream(out / "sim-0123").put('x');  // a binary of an earlier layout: nhgen's
  // what an nhgen killed by SIGKILL left (its pid no longer runs) goes with the next command
  fs::create_directories(s.root / ".gen.tmp.4194000" / "code");
  ASSERT_NE(::kill(4194000, 0), 0);
  r = test::run_nhgen(fmt::format("generate {} -o {}", test::example("four_wheel_car"), out.string()));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(slurp(out / "meta.hpp"), "stale\n");
  EXPECT_FALSE(fs::exists(out / "sim-0123"));
  EXPECT_EQ(std::distance(fs::directory_iterator(out), fs::directory_iterator()), 9);
  EXPECT_EQ(temporaries(s.root), std::vector<std::string>{});
  EXPECT_EQ(std::distance(fs::directory_iterator(s.root), fs::directory_iterator()), 1) << "litter beside the folder";
}

// The journal parts an interrupted sweep into `out` left beside it.
std::uintmax_t journal_bytes(const fs::path& out) {
  std::uintmax_t n = 0;
  std::error_code ec;
  const fs::path j = out.parent_path() / ("." + out.filename().string() + ".nhgen-sweep");
  for (auto it = fs::recursive_directory_iterator(j, ec); it != fs::recursive_directory_iterator(); it.increment(ec))
    if (it->path().filename().string().rfind("part-", 0) == 0) n += fs::file_size(it->path(), ec);
  return n;
}

// SIGINT mid-sweep keeps the finished samples beside DIR; --resume runs only
// the rest and writes what an uninterrupted sweep writes, byte for byte; a
// --resume with other options is refused (2) and leaves the journal usable.
TEST(Interrupt, SweepResumesWhereItStopped) {
  Scratch s("resume");
  const std::string spec = test::source_path("tests/report/unicycle_wheel.yaml");
  const fs::path out = s.root / "out", fresh = s.root / "fresh";
  const std::vector<std::string> args = {"sweep", spec, "--out", out.string(), "--samples", "3000", "--threads", "2", "--quiet"};
  {
    Nhgen n(args, s.root, "cut");
    const auto end = Clock::now() + std::chrono::seconds(120);
    while (journal_bytes(out) == 0 && Clock::now() < end && !n.wait(0.05)) {
    }
    ASSERT_GT(journal_bytes(out), 0u) << "no sample was journaled: " << n.err();
    ASSERT_EQ(::kill(n.pid, SIGINT), 0);
    ASSERT_TRUE(n.wait(60)) << n.err();
    if (n.status == 0) GTEST_SKIP() << "the sweep finished before the interrupt arrived";
    EXPECT_EQ(n.status, 130) << n.err();
    EXPECT_NE(n.err().find("--resume goes on"), std::string::npos) << n.err();
  }
  EXPECT_FALSE(fs::exists(out)) << "a partial output folder";
  {
    std::vector<std::string> other = args;
    other.insert(other.end(), {"--resume", "--seed", "99"});
    Nhgen n(other, s.root, "other");
    ASSERT_TRUE(n.wait(120)) << n.err();
    EXPECT_EQ(n.status, 2) << n.err();
    EXPECT_NE(n.err().find("another sweep's"), std::string::npos) << n.err();
    EXPECT_EQ(n.err().find("internal error"), std::string::npos) << n.err();
    EXPECT_FALSE(fs::exists(out));
  }
  std::vector<std::string> resume = args;
  resume.push_back("--resume");
  Nhgen n(resume, s.root, "resume");
  ASSERT_TRUE(n.wait(300)) << n.err();
  ASSERT_EQ(n.status, 0) << n.err();
  const std::string said = slurp(s.root / "resume.out") + n.err();
  const size_t at = said.find("resuming: ");
  ASSERT_NE(at, std::string::npos) << said;
  const long long finished = std::stoll(said.substr(at + 10));
  EXPECT_GT(finished, 0) << said;
  EXPECT_LT(finished, 3000) << said;
  EXPECT_NE(said.find(fmt::format("({} samples resumed)", finished)), std::string::npos) << said;
  EXPECT_EQ(journal_bytes(out), 0u) << "the journal stays after a complete sweep";
  EXPECT_FALSE(fs::exists(s.root / ".out.nhgen-sweep"));
  std::vector<std::string> again = args;
  again[3] = fresh.string();
  Nhgen f(again, s.root, "fresh");
  ASSERT_TRUE(f.wait(300)) << f.err();
  ASSERT_EQ(f.status, 0) << f.err();
  EXPECT_EQ(slurp(out / "sweep.json"), slurp(fresh / "sweep.json"));
  EXPECT_EQ(slurp(out / "sweep_samples.csv"), slurp(fresh / "sweep_samples.csv"));
}

}  // namespace
}  // namespace nhgen
