#include "cli/sim_commands.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <signal.h>
#include <stdio.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>
#include <sstream>
#include <thread>

#include "algebra/work_limits.h"
#include "cli/child_process.h"
#include "cli/pipeline.h"
#include "cli/run_plots.h"
#include "emit/units.h"
#include "spec/spec_error.h"
#include "spec/spec_loader.h"
#include "synthesis/law_report.h"

namespace fs = std::filesystem;

namespace nhgen {

std::string nhgen_home() {
  const char* env = std::getenv("NHGEN_HOME");
  return env && *env ? env : NHGEN_SOURCE_DIR;
}

namespace {

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// An output path nhgen will not use: exit 2 (main() reports filesystem errors
// as bad input) with this message alone.
class OutputError : public fs::filesystem_error {
 public:
  OutputError(const std::string& message, const fs::path& p)
      : fs::filesystem_error(message, p, std::make_error_code(std::errc::invalid_argument)), message_(message) {}
  const char* what() const noexcept override { return message_.c_str(); }

 private:
  std::string message_;
};

void write_file(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  out.close();
  if (!out) throw fs::filesystem_error("cannot write", path, std::make_error_code(std::errc::io_error));
}

// ------------------------------------------------------------ the output folder
//
// Everything a command writes goes into a temporary sibling of DIR
// (.<name>.tmp.<pid>) that replaces DIR when complete (an atomic exchange of
// the two folders, then the old one is deleted), so DIR is always either the
// previous complete set or the new complete set. An existing DIR is replaced
// only when everything in it is something nhgen writes.

struct OutputTarget {
  fs::path final;   // DIR, absolute
  fs::path parent;  // its folder
  std::string name; // its last component
  fs::path sibling(const std::string& what) const { return parent / ("." + name + "." + what); }
};

bool contains(const fs::path& outer, const fs::path& inner) {
  auto o = outer.begin(), i = inner.begin();
  for (; o != outer.end(); ++o, ++i)
    if (i == inner.end() || *o != *i) return false;
  return true;
}

OutputTarget resolve_output(const std::string& out) {
  if (out.empty()) throw OutputError("the output folder is empty", out);
  fs::path p = fs::weakly_canonical(fs::absolute(out));
  if (p.filename().empty()) p = p.parent_path();
  if (p == p.root_path() || p.filename() == "." || p.filename() == "..")
    throw OutputError(fmt::format("--out {}: not usable as an output folder (nhgen replaces it as a whole)", out), p);
  std::error_code ec;
  const fs::path cwd = fs::weakly_canonical(fs::current_path(ec));
  if (!ec && contains(p, cwd))
    throw OutputError(fmt::format("--out {}: the folder holds the current directory, and nhgen replaces its output "
                                  "folder as a whole: choose another folder", out),
                      p);
  return {p, p.parent_path(), p.filename().string()};
}

// A temporary of an earlier nhgen or simulator: <file>.tmp<pid>, <file>.tmp.<pid>.<n>.
bool is_leftover(const std::string& name) {
  const size_t at = name.rfind(".tmp");
  if (at == std::string::npos || at == 0) return false;
  const std::string rest = name.substr(at + 4);
  return rest.find_first_of("0123456789") != std::string::npos &&
         rest.find_first_not_of("0123456789.") == std::string::npos;
}

bool is_code_file(const std::string& name, const std::vector<EmittedFile>& files) {
  static const std::set<std::string> known = {"plant.hpp", "transform.hpp", "controller.hpp", "meta.hpp",
                                              "model.hpp", "main.cpp",      "CMakeLists.txt"};
  if (known.count(name) || name.rfind("sim-", 0) == 0 || is_leftover(name)) return true;
  for (const auto& f : files)
    if (f.name == name) return true;
  return false;
}

bool is_run_file(const std::string& name) {
  static const std::set<std::string> known = {"summary.json", "sweep.json", "law.txt", "law.json"};
  if (known.count(name) || is_leftover(name)) return true;
  auto numbered = [&](const char* ext) {
    const std::string e = ext;
    if (name.rfind("run_", 0) != 0 || name.size() <= 4 + e.size() || name.compare(name.size() - e.size(), e.size(), e))
      return false;
    const std::string k = name.substr(4, name.size() - 4 - e.size());
    return k.find_first_not_of("0123456789") == std::string::npos;
  };
  return numbered(".csv") || numbered(".svg");
}

// Refuses (exit 2, before anything is written) a DIR that holds anything nhgen does not write.
void check_replaceable(const OutputTarget& t, bool code_only, const std::vector<EmittedFile>& files) {
  std::error_code ec;
  const auto st = fs::symlink_status(t.final, ec);
  if (ec || !fs::exists(st)) return;
  if (!fs::is_directory(st)) throw OutputError(fmt::format("--out {}: exists and is not a folder", t.final.string()), t.final);
  auto refuse = [&](const fs::path& what) {
    throw OutputError(fmt::format("--out {}: holds '{}', which nhgen did not write; nhgen replaces its output folder "
                                  "as a whole: choose a new or empty folder, or remove that one",
                                  t.final.string(), fs::relative(what, t.final).generic_string()),
                      t.final);
  };
  for (const auto& e : fs::directory_iterator(t.final)) {
    const std::string n = e.path().filename().string();
    if (code_only) {
      if (!is_code_file(n, files) || e.is_directory()) refuse(e.path());
    } else if (n == "code" && e.is_directory() && !e.is_symlink()) {
      for (const auto& c : fs::directory_iterator(e.path()))
        if (!is_code_file(c.path().filename().string(), files) || c.is_directory()) refuse(c.path());
    } else if (!is_run_file(n) || e.is_directory()) {
      refuse(e.path());
    }
  }
}

// .<name>.tmp.<pid> / .<name>.old.<pid> of an nhgen that no longer runs (killed
// with SIGKILL, or the machine stopped).
void remove_stale(const OutputTarget& t) {
  std::error_code ec;
  if (!fs::is_directory(t.parent, ec)) return;
  const std::string prefix = "." + t.name + ".";
  for (const auto& e : fs::directory_iterator(t.parent, ec)) {
    const std::string n = e.path().filename().string();
    if (n.rfind(prefix, 0) != 0) continue;
    const std::string rest = n.substr(prefix.size());
    for (const char* kind : {"tmp.", "old."}) {
      if (rest.rfind(kind, 0) != 0) continue;
      const std::string pid = rest.substr(4);
      if (pid.empty() || pid.find_first_not_of("0123456789") != std::string::npos) continue;
      const long p = std::strtol(pid.c_str(), nullptr, 10);
      if (p > 0 && ::kill(static_cast<pid_t>(p), 0) != 0 && errno == ESRCH) fs::remove_all(e.path(), ec);
    }
  }
}

// The temporary folder a command writes into.
class StagedOutput {
 public:
  explicit StagedOutput(const OutputTarget& t) : target_(t), temp_(t.sibling(fmt::format("tmp.{}", ::getpid()))) {
    OutputSection s;
    remove_stale(t);
    fs::create_directories(t.parent);
    fs::remove_all(temp_.path());
    fs::create_directory(temp_.path());
  }
  const fs::path& dir() const { return temp_.path(); }

  // Puts the folder in place of DIR; call inside an OutputSection.
  void commit() {
    const fs::path& tmp = temp_.path();
    const fs::path& dir = target_.final;
    auto no_flags = [](int e) { return e == EINVAL || e == ENOSYS || e == EOPNOTSUPP; };
    for (int attempt = 0; attempt < 5; ++attempt) {
      // DIR missing: in place, unless it appeared meanwhile
      if (::renameat2(AT_FDCWD, tmp.c_str(), AT_FDCWD, dir.c_str(), RENAME_NOREPLACE) == 0) {
        temp_.release();
        return;
      }
      int e = errno;
      if (!no_flags(e)) {
        if (e != EEXIST && e != ENOTEMPTY) fail(e);
        // DIR there: swap the two folders in one step; the old set is then at tmp and goes with it
        if (::renameat2(AT_FDCWD, tmp.c_str(), AT_FDCWD, dir.c_str(), RENAME_EXCHANGE) == 0) {
          std::error_code ec;
          fs::remove_all(tmp, ec);
          return;
        }
        e = errno;
        if (e == ENOENT) continue;  // DIR went meanwhile
        if (!no_flags(e)) fail(e);
      }
      // a file system without renameat2's flags: move the old set away, the new one in
      std::error_code ec;
      if (!fs::exists(dir, ec)) {
        fs::rename(tmp, dir, ec);
        if (!ec) {
          temp_.release();
          return;
        }
        continue;
      }
      TemporaryPath old(target_.sibling(fmt::format("old.{}", ::getpid())));
      fs::remove_all(old.path(), ec);
      fs::rename(dir, old.path(), ec);
      if (ec) continue;
      fs::rename(tmp, dir, ec);
      if (!ec) {
        temp_.release();
        return;  // the old set goes with `old`
      }
      fs::rename(old.path(), dir, ec);  // put the previous set back
    }
    fail(EEXIST);
  }

 private:
  [[noreturn]] void fail(int err) {
    throw fs::filesystem_error("cannot put the output folder in place", temp_.path(), target_.final,
                               std::error_code(err, std::generic_category()));
  }
  OutputTarget target_;
  TemporaryPath temp_;
};

// The compile cache of DIR, .<name>.nhgen-cache beside it: sim-<hash>
// binaries compiled but not yet in a complete DIR (a run still going, or one
// that was interrupted or failed), and `lock`, held (flock) to look up or
// compile a binary and to put DIR in place. A commit removes the folder (its
// binary is then in DIR/code, where the next run finds it), so nothing stays
// beside DIR after a complete run. The lock file may be removed by its holder:
// a waiter checks that the file it locked is still the one at the path.
class CacheLock {
 public:
  CacheLock(const fs::path& cache, const std::string& waiting_message, bool quiet) : cache_(cache) {
    const fs::path path = cache / "lock";
    bool told = false;
    for (;;) {
      {
        OutputSection s;
        fs::create_directories(cache);
      }
      check_interrupt();
      fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
      if (fd_ < 0) {
        if (errno == ENOENT) continue;  // the folder went meanwhile
        throw fs::filesystem_error("cannot open the lock file", path, std::error_code(errno, std::generic_category()));
      }
      if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
        if (!quiet && !told) std::cerr << waiting_message << std::flush;
        told = true;
        // an interrupt while waiting ends nhgen from the interrupt thread
        while (::flock(fd_, LOCK_EX) != 0)
          if (errno != EINTR) throw fs::filesystem_error("cannot lock", path, std::error_code(errno, std::generic_category()));
      }
      struct stat held {}, named {};
      if (::fstat(fd_, &held) == 0 && ::stat(path.c_str(), &named) == 0 && held.st_dev == named.st_dev &&
          held.st_ino == named.st_ino)
        return;
      ::close(fd_);  // removed by the previous holder: lock the new one
      fd_ = -1;
    }
  }
  ~CacheLock() {
    if (fd_ >= 0) ::close(fd_);
  }
  CacheLock(const CacheLock&) = delete;
  CacheLock& operator=(const CacheLock&) = delete;
  // Removes the cache folder (lock included); the lock is held until destruction.
  void remove_cache() {
    std::error_code ec;
    fs::remove_all(cache_, ec);
  }
  // The same when it holds no binary (a compile that failed or was interrupted).
  void remove_cache_if_empty() {
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(cache_, ec))
      if (e.path().filename() != "lock") return;
    remove_cache();
  }

 private:
  fs::path cache_;
  int fd_ = -1;
};

// A hard link, else a copy (another file system).
void link_or_copy(const fs::path& from, const fs::path& to) {
  std::error_code ec;
  fs::remove(to, ec);
  fs::create_hard_link(from, to, ec);
  if (ec) fs::copy_file(from, to, fs::copy_options::overwrite_existing);
}

// ------------------------------------------------------------ emission

struct Emitted {
  std::vector<EmittedFile> files;
  std::string system;
  System sys;
  std::string law_text, law_json;
};

// code_dir: where the files will finally be (the runtime path in CMakeLists.txt is relative to it).
Emitted emit_for(const SimCommand& c, const fs::path& code_dir) {
  Pipeline p = analyse_for_synthesis(c.spec);
  ControlLaw law = synthesize_law(p, c.method);
  EmitOptions o;
  o.templates_dir = nhgen_home() + "/templates";
  fs::path runtime = fs::weakly_canonical(fs::path(nhgen_home()) / "runtime");
  fs::path base = fs::weakly_canonical(code_dir);
  o.runtime_dir = c.runtime_dir.empty() ? fs::relative(runtime, base).generic_string() : c.runtime_dir;
  o.spec_text = read_file(c.spec);
  o.spec_name = fs::path(c.spec).filename().string();
  return {emit_system(p.sys, p.chained ? &*p.chained : nullptr, law, o), p.sys.name, p.sys, law_text(p.sys, law),
          law_json(p.sys, law).dump(2) + "\n"};
}

void write_all(const fs::path& dir, const std::vector<EmittedFile>& files) {
  OutputSection s;
  fs::create_directories(dir);
  for (const auto& f : files) write_file(dir / f.name, f.text);
}

bool same_code(const fs::path& dir, const std::vector<EmittedFile>& files) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return false;
  for (const auto& f : files)
    if (!fs::exists(dir / f.name, ec) || read_file((dir / f.name).string()) != f.text) return false;
  return true;
}

// ------------------------------------------------------------ how big a run is

// t_final's location; the spec's first line when it has no simulation block.
SourceLocation t_final_location(const SimulationSpec& sim, const std::string& file) {
  return sim.t_final_where.line > 0 ? sim.t_final_where : SourceLocation{file, 1, 1};
}

// Refuses a run past kMaxStepsPerRun; returns the CSV log stride that keeps a
// CSV within kMaxCsvRows rows.
long long plan_simulation(const System& sys) {
  const SimulationSpec sim = sys.simulation ? *sys.simulation : SimulationSpec{};
  const double periods = sim.t_final / sim.step;
  if (!(periods <= kMaxStepsPerRun))
    throw SpecError(t_final_location(sim, sys.source_file), "simulation.t_final",
                    fmt::format("t_final / step = {:g} / {:g} = {:.3g} integration steps per run, more than the "
                                "limit of {:.0e} (docs/simulation.md): shorten t_final or lengthen simulation.step",
                                sim.t_final, sim.step, periods, kMaxStepsPerRun));
  const long long n = std::max(1LL, std::llround(periods));
  // rows: every stride-th of the n periods, and the final sample
  return std::max(1LL, (n + kMaxCsvRows - 2) / (kMaxCsvRows - 1));
}

// ------------------------------------------------------------ the compiler

std::vector<std::string> compiler_command() {
  const char* env = std::getenv("CXX");
  std::vector<std::string> cmd;
  std::istringstream words(env && *env ? env : "c++");  // "ccache g++" works as with a shell
  for (std::string w; words >> w;) cmd.push_back(w);
  if (cmd.empty()) cmd.push_back("c++");
  return cmd;
}

// Compiles main.cpp once per content hash of the emitted files and the
// command; returns the binary inside code_dir.
fs::path build_simulator(const OutputTarget& t, const fs::path& code_dir, const std::vector<EmittedFile>& files,
                         bool adaptive, bool quiet) {
  const std::vector<std::string> cxx = compiler_command();
  const fs::path runtime = fs::path(nhgen_home()) / "runtime";
  // Boost.Odeint only when the adaptive integrator is asked for: it is half the compile time.
  // No Eigen: the runtime and the emitted code use std::array only.
  std::vector<std::string> flags = {"-std=c++17", "-O2", "-DNDEBUG", "-pthread"};
  if (!adaptive) flags.push_back("-DNHGEN_NO_ODEINT");
  // the key: compiler, flags, every runtime header and every emitted file
  std::string all;
  for (const auto& w : cxx) all += (all.empty() ? "" : " ") + w;
  all += '\0';
  for (size_t k = 0; k < flags.size(); ++k) all += (k ? " " : "") + flags[k];
  std::vector<fs::path> headers;
  for (const auto& h : fs::directory_iterator(runtime / "nhgen")) headers.push_back(h.path());
  std::sort(headers.begin(), headers.end());
  for (const auto& h : headers) all += h.filename().string() + '\0' + read_file(h.string());
  for (const auto& f : files) all += f.name + '\0' + f.text;
  const std::string name = "sim-" + content_hash(all);
  const fs::path cache = t.sibling("nhgen-cache");
  const fs::path cached = cache / name, in_dir = t.final / "code" / name, bin = code_dir / name;
  CacheLock lock(cache, fmt::format("nhgen: waiting for another nhgen compiling for {}\n", t.final.string()), quiet);
  struct DropEmptyCache {  // on the way out by an exception: no empty cache folder left beside DIR
    CacheLock& lock;
    int exceptions = std::uncaught_exceptions();
    ~DropEmptyCache() {
      if (std::uncaught_exceptions() > exceptions) lock.remove_cache_if_empty();
    }
  } drop{lock};
  std::error_code ec;
  fs::path found;
  if (fs::exists(cached, ec)) found = cached;        // compiled by a run not (yet) complete
  else if (fs::exists(in_dir, ec)) found = in_dir;   // in the complete DIR
  if (!found.empty()) {
    if (!quiet) std::cerr << "nhgen: simulator up to date (" << name << ")\n";
  } else {
    TemporaryPath tmp(cache / fmt::format("{}.tmp.{}", name, ::getpid()));
    std::vector<std::string> cmd = cxx;
    cmd.insert(cmd.end(), flags.begin(), flags.end());
    for (const std::string& a : {std::string("-I"), code_dir.string(), std::string("-I"), runtime.string(),
                                 (code_dir / "main.cpp").string(), std::string("-o"), tmp.path().string()})
      cmd.push_back(a);
    if (!quiet) std::cerr << "nhgen: compiling the simulator\n";
    const ChildStatus st = run_child(cmd);
    if (!st.ok())
      throw std::runtime_error(fmt::format("compiling the generated simulator failed ({}): {}", st.describe(),
                                           command_line(cmd)));
    OutputSection s;
    fs::rename(tmp.path(), cached);
    tmp.release();
    found = cached;
  }
  {
    OutputSection s;
    link_or_copy(found, bin);
  }
  check_interrupt();
  return bin;
}

void run_simulator(const std::vector<std::string>& argv) {
  const ChildStatus st = run_child(argv);
  if (!st.ok()) throw std::runtime_error(fmt::format("the generated simulator failed ({})", st.describe()));
}

// Everything up to a compiled simulator in the staged folder's code/.
struct Prepared {
  OutputTarget target;
  Emitted e;
  long long log_stride = 1;
};

Prepared prepare(const SimCommand& c, bool needs_box) {
  Prepared p;
  p.target = resolve_output(c.out);
  // the size of the run is refused before the (slower) analysis
  p.log_stride = plan_simulation(load_system(c.spec));
  p.e = emit_for(c, p.target.final / "code");  // a bad spec fails here, before anything is written
  const auto& sim = p.e.sys.simulation;
  if (needs_box && (!sim || !sim->sweep || sim->sweep->box.empty()))
    throw SpecError(sim ? sim->where : SourceLocation{p.e.sys.source_file, 1, 1}, "simulation.sweep.box",
                    "a sweep needs simulation.sweep.box (the ranges of the initial conditions to sample)");
  check_replaceable(p.target, false, p.e.files);
  // the symbolic work is done: a long compile or simulation is not cut by its time limit
  set_work_limits(WorkLimits{0, work_limits().max_nodes});
  return p;
}

// Results of the other command (run <-> sweep) in the old DIR stay when they
// belong to the same emitted code.
void carry_over(const Prepared& p, const fs::path& staged, bool run_outputs) {
  const fs::path old = p.target.final;
  if (!same_code(old / "code", p.e.files)) return;
  OutputSection s;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(old, ec)) {
    const std::string n = e.path().filename().string();
    const bool run_output = n != "sweep.json" && n != "code" && is_run_file(n) && !is_leftover(n);
    if (e.is_regular_file() && (run_outputs ? run_output : n == "sweep.json") && !fs::exists(staged / n))
      link_or_copy(e.path(), staged / n);
  }
}

void commit(const Prepared& p, StagedOutput& staged, bool quiet) {
  CacheLock lock(p.target.sibling("nhgen-cache"),
                 fmt::format("nhgen: waiting for another nhgen writing {}\n", p.target.final.string()), quiet);
  {
    OutputSection s;
    staged.commit();
    lock.remove_cache();  // the binary is in DIR/code now
  }
  check_interrupt();
}

}  // namespace

int generate_command(const SimCommand& c) {
  const OutputTarget t = resolve_output(c.out);
  Emitted e = emit_for(c, t.final);
  check_replaceable(t, true, e.files);
  StagedOutput staged(t);
  write_all(staged.dir(), e.files);
  check_interrupt();
  {
    OutputSection s;
    staged.commit();
  }
  check_interrupt();
  std::cout << fmt::format("nhgen: wrote {} files for {} to {}\n", e.files.size(), e.system, c.out);
  return 0;
}

int run_command(const SimCommand& c) {
  Prepared p = prepare(c, false);
  StagedOutput staged(p.target);
  const fs::path code = staged.dir() / "code";
  write_all(code, p.e.files);
  check_interrupt();
  const fs::path bin = build_simulator(p.target, code, p.e.files, c.integrator == "adaptive", c.quiet);
  if (!c.quiet && p.log_stride > 1)
    std::cerr << fmt::format("nhgen: the CSV keeps one step in {} (at most {} rows per run)\n", p.log_stride,
                             kMaxCsvRows);
  std::cout << std::flush;
  run_simulator({bin.string(), "run", "--out", staged.dir().string(), "--integrator", c.integrator, "--log-stride",
                 std::to_string(p.log_stride)});
  {  // the equations and plots beside the metrics
    OutputSection s;
    write_file(staged.dir() / "law.txt", p.e.law_text);
    write_file(staged.dir() / "law.json", p.e.law_json);
    const double radius = p.e.sys.simulation ? p.e.sys.simulation->success_radius : 1e-2;
    const size_t runs = p.e.sys.simulation ? p.e.sys.simulation->initial_conditions.size() : 0;
    for (size_t k = 0; k < runs; ++k) {
      const fs::path csv = staged.dir() / fmt::format("run_{}.csv", k);
      if (fs::exists(csv)) write_run_plot(csv.string(), (staged.dir() / fmt::format("run_{}.svg", k)).string(), p.e.sys, radius);
    }
  }
  check_interrupt();
  carry_over(p, staged.dir(), false);
  check_interrupt();
  commit(p, staged, c.quiet);
  if (!c.quiet)
    std::cerr << fmt::format("nhgen: {}/summary.json, run_<k>.csv and run_<k>.svg (plots), law.txt (the equations)\n",
                             c.out);
  return 0;
}

int sweep_command(const SimCommand& c) {
  Prepared p = prepare(c, true);
  StagedOutput staged(p.target);
  const fs::path code = staged.dir() / "code";
  write_all(code, p.e.files);
  check_interrupt();
  const fs::path bin = build_simulator(p.target, code, p.e.files, c.integrator == "adaptive", c.quiet);
  std::vector<std::string> args = {bin.string(), "sweep", "--out", staged.dir().string(), "--integrator", c.integrator};
  if (c.samples > 0) args.insert(args.end(), {"--samples", std::to_string(c.samples)});
  args.insert(args.end(), {"--threads", std::to_string(c.threads > 0 ? c.threads
                                                                      : std::max(1u, std::thread::hardware_concurrency()))});
  if (c.seed >= 0) args.insert(args.end(), {"--seed", std::to_string(c.seed)});
  if (c.quiet) args.push_back("--no-progress");
  std::cout << std::flush;
  run_simulator(args);
  carry_over(p, staged.dir(), true);
  check_interrupt();
  commit(p, staged, c.quiet);
  return 0;
}

}  // namespace nhgen
