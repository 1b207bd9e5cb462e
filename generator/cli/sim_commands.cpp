#include "cli/sim_commands.h"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <stdexcept>
#include <thread>

#include <unistd.h>

#include "algebra/work_limits.h"
#include "build/child_process.h"
#include "build/install_layout.h"
#include "build/output_folder.h"
#include "build/simulator_build.h"
#include "emit/units.h"
#include "report/combined_summary.h"
#include "report/law_report.h"
#include "report/html_report.h"
#include "report/run_plots.h"
#include "sim/interpreted_run.h"
#include "sim/simulation_plan.h"
#include "spec/spec_error.h"
#include "spec/spec_loader.h"
#include "synthesis/analysed_system.h"
#include "synthesis/method.h"

namespace fs = std::filesystem;

namespace nhgen {
namespace {

struct Emitted {
  std::vector<EmittedFile> files;
  ControlLaw law;
  std::string law_text, law_json;
};

// code_dir: where the files will finally be (the runtime path in CMakeLists.txt is relative to it).
EmitOptions emit_options(const SimCommand& c, const fs::path& code_dir) {
  EmitOptions o;
  o.templates_dir = templates_dir().string();
  fs::path runtime = fs::weakly_canonical(runtime_include_dir());
  fs::path base = fs::weakly_canonical(code_dir);
  o.runtime_dir = c.runtime_dir.empty() ? fs::relative(runtime, base).generic_string() : c.runtime_dir;
  // --runtime-dir names a source tree's runtime/ (its simulator/ inside), as before
  // (written as given, relative to where the files will be; an absolute install
  // <prefix>/include has no simulator/: its sources are <prefix>/share/nhgen/simulator)
  std::error_code ec;
  const fs::path given(c.runtime_dir);
  const fs::path installed = given.parent_path() / "share" / "nhgen" / "simulator";
  if (c.runtime_dir.empty())
    o.simulator_dir = fs::relative(fs::weakly_canonical(simulator_source_dir()), base).generic_string();
  else if (given.is_absolute() && !fs::exists(given / "simulator", ec) && fs::exists(installed / "CMakeLists.txt", ec))
    o.simulator_dir = installed.generic_string();
  else
    o.simulator_dir = (given / "simulator").generic_string();
  o.python = c.python;
  o.spec_text = read_file(c.spec);
  o.spec_name = fs::path(c.spec).filename().string();
  return o;
}

Emitted emit_law(const AnalysedSystem& a, ControlLaw law, const EmitOptions& o) {
  Emitted e;
  e.files = emit_system(a.sys, a.chained ? &*a.chained : nullptr, law, o);
  e.law_text = law_text(a.sys, law);
  e.law_json = law_json(a.sys, law).dump(2) + "\n";
  e.law = std::move(law);
  return e;
}

void run_simulator(const std::vector<std::string>& argv) {
  const ChildStatus st = run_child(argv);
  if (st.signal == 0 && st.exit_code == 2) throw SimulatorRefused("the generated simulator refused the command");
  if (!st.ok()) throw std::runtime_error(fmt::format("the generated simulator failed ({})", st.describe()));
}

// mpirun (Open MPI) for `sweep --ranks`: the one CMake found, else the first on PATH.
std::string find_mpirun(const MpiBuild& mpi) {
  std::error_code ec;
  if (!mpi.mpiexec.empty() && fs::is_regular_file(mpi.mpiexec, ec)) return mpi.mpiexec;
  return find_command("mpirun").string();
}

// One method's emitted code and where it goes inside DIR ("" or its folder).
struct MethodJob {
  std::string folder;
  Emitted e;
};

// Everything up to the emitted code of every method the command runs.
struct Prepared {
  OutputTarget target;
  AnalysedSystem a;
  std::vector<MethodJob> jobs;
  std::vector<std::pair<std::string, std::string>> skipped;  // --method all: a method that applies but refused
  long long log_stride = 1;
};

Prepared prepare(const SimCommand& c, bool needs_box) {
  Prepared p;
  p.target = resolve_output(c.out);
  // the size of the run is refused before the (slower) analysis
  p.log_stride = plan_simulation(load_system(c.spec));
  p.a = analyse_system(c.spec);  // a bad spec fails here, before anything is written
  if (c.method == "all") {
    AllLaws all = synthesize_all(p.a);
    p.skipped = all.refused;
    if (all.laws.empty()) throw SpecError({c.spec, 1, 1}, "controller.method", "no method applies to this spec (nhgen synthesize --method list)");
    for (auto& [name, law] : all.laws)
      p.jobs.push_back({name, emit_law(p.a, std::move(law), emit_options(c, p.target.final / name / "code"))});
  } else {
    p.jobs.push_back({"", emit_law(p.a, synthesize_law(p.a, c.method), emit_options(c, p.target.final / "code"))});
  }
  if (needs_box) check_sweep_box(p.a.sys);
  for (const auto& [m, why] : p.skipped)
    if (!c.quiet) std::cerr << fmt::format("nhgen: method {} applies but is not run: {}\n", m, why);
  std::vector<EmittedFile> all;
  for (const auto& j : p.jobs) all.insert(all.end(), j.e.files.begin(), j.e.files.end());
  check_replaceable(p.target, false, all);
  // the symbolic work is done: a long compile or simulation is not cut by its time limit
  set_work_limits(WorkLimits{0, work_limits().max_nodes});
  return p;
}

// Writes a job's code into the staged folder and compiles it; returns the binary.
// With ranks > 0 it links the MPI variant of the simulator application.
// A method's emitted code into its folder of the staged output.
fs::path write_job_code(const SimCommand& c, const MethodJob& j, const fs::path& staged) {
  const fs::path code = staged / j.folder / "code";
  write_all(code, j.e.files);
  check_interrupt();
  if (!c.quiet && !j.folder.empty()) std::cerr << fmt::format("nhgen: method {}\n", j.folder);
  return code;
}

// `lanes`: a sweep's, whose samples step side by side in SIMD lanes.
fs::path build_job(const SimCommand& c, const Prepared& p, const MethodJob& j, const fs::path& staged,
                   bool lanes = false) {
  const fs::path code = write_job_code(c, j, staged);
  if (c.ranks > 0) {
    const MpiBuild mpi = mpi_build();
    return build_simulator(p.target, code, j.e.files, runtime_include_dir(), mpi.library, c.integrator == "adaptive",
                           c.quiet, j.folder, mpi.link, lanes);
  }
  return build_simulator(p.target, code, j.e.files, runtime_include_dir(), simulator_library(),
                         c.integrator == "adaptive", c.quiet, j.folder, {}, lanes);
}

// The law's equations beside its results.
void write_law_files(const fs::path& dir, const MethodJob& j) {
  OutputSection s;
  write_file(dir / "law.txt", j.e.law_text);
  write_file(dir / "law.json", j.e.law_json);
}

// Results of the other command (run <-> sweep) in the old DIR stay when they
// belong to the same emitted code.
void carry_over(const Prepared& p, const fs::path& staged, bool run_outputs) {
  bool all_same = true;
  for (const auto& j : p.jobs) {
    const fs::path old = p.target.final / j.folder;
    if (!same_code(old / "code", j.e.files)) {
      all_same = false;
      continue;
    }
    OutputSection s;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(old, ec)) {
      const std::string n = e.path().filename().string();
      const bool sweep_output = n == "sweep.json" || n == "sweep_samples.csv";
      const bool run_output = !sweep_output && n != "code" && n != "report.html" && is_run_file(n) && !is_leftover(n);
      if (e.is_regular_file() && (run_outputs ? run_output : sweep_output) && !fs::exists(staged / j.folder / n))
        link_or_copy(e.path(), staged / j.folder / n);
    }
  }
  // `--method all`: the summary of every method's runs, when every method's code is the same
  const fs::path top = p.target.final / "summary.json";
  std::error_code ec;
  if (run_outputs && all_same && !p.jobs.front().folder.empty() && fs::is_regular_file(top, ec) &&
      !fs::exists(staged / "summary.json")) {
    OutputSection s;
    link_or_copy(top, staged / "summary.json");
  }
}

// `run --method all`: DIR/summary.json over the methods' own (report/combined_summary.h).
void write_all_summary(const Prepared& p, const fs::path& staged) {
  std::vector<std::pair<std::string, nlohmann::json>> per_method;
  for (const auto& j : p.jobs) {
    std::ifstream f(staged / j.folder / "summary.json");
    if (f) per_method.emplace_back(j.folder, nlohmann::json::parse(f));
  }
  write_file(staged / "summary.json", combined_summary(p.a.sys.name, per_method, p.skipped).dump(2) + "\n");
}

// report.html from what the staged folder holds (this command's results and
// those carried over from the other command).
void write_report(const SimCommand& c, const Prepared& p, const fs::path& staged) {
  AnalysisReport analysis;
  analysis.larc = p.a.larc;
  analysis.chained = p.a.chained;
  ReportInput in;
  in.sys = &p.a.sys;
  in.analysis = &analysis;
  in.spec_name = fs::path(c.spec).filename().string();
  for (const auto& j : p.jobs)
    in.methods.push_back({j.e.law, staged / j.folder, j.folder.empty() ? "" : j.folder + "/"});
  in.not_run = p.skipped;
  // a report that cannot be made does not throw away the simulation's results
  std::string html;
  try {
    html = html_report(in);
  } catch (const Interrupted&) {
    throw;
  } catch (const std::exception& e) {
    std::cerr << fmt::format("nhgen: warning: report.html not written: {}\n", e.what());
    return;
  }
  OutputSection s;
  write_file(staged / "report.html", html);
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
  if (c.method == "all") throw SpecError({c.spec, 1, 1}, "--method", "generate writes one law: name a method (all is for run and sweep)");
  const OutputTarget t = resolve_output(c.out);
  const AnalysedSystem a = analyse_system(c.spec);
  Emitted e = emit_law(a, synthesize_law(a, c.method), emit_options(c, t.final));
  check_replaceable(t, true, e.files);
  StagedOutput staged(t);
  write_all(staged.dir(), e.files);
  check_interrupt();
  {
    OutputSection s;
    staged.commit();
  }
  check_interrupt();
  std::cout << fmt::format("nhgen: wrote {} files for {} to {}\n", e.files.size(), a.sys.name, c.out);
  return 0;
}

int run_command(const SimCommand& c) {
  if (c.no_compile && c.integrator != "rk4")
    throw SpecError({c.spec, 1, 1}, "--integrator", "--no-compile integrates with rk4 only (the adaptive integrator is compiled code)");
  Prepared p = prepare(c, false);
  StagedOutput staged(p.target);
  if (!c.quiet && p.log_stride > 1)
    std::cerr << fmt::format("nhgen: the CSV keeps one step in {} (at most {} rows per run)\n", p.log_stride,
                             kMaxCsvRows);
  const double radius = p.a.sys.simulation ? p.a.sys.simulation->success_radius : 1e-2;
  const size_t runs = p.a.sys.simulation ? p.a.sys.simulation->initial_conditions.size() : 0;
  for (const auto& j : p.jobs) {
    const fs::path dir = staged.dir() / j.folder;
    if (c.no_compile) {
      write_job_code(c, j, staged.dir());  // as a compiled run has it, not compiled
      std::cout << std::flush;
      const ChainedForm* cf = p.a.chained ? &*p.a.chained : nullptr;
      const int status = run_interpreted(p.a.sys, cf, j.e.law,
                                         {"--out", dir.string(), "--log-stride", std::to_string(p.log_stride)});
      std::cout << std::flush;
      if (status == 2) throw SimulatorRefused("the in-process simulator refused the command");
      if (status != 0) throw std::runtime_error(fmt::format("the in-process simulator failed (exit status {})", status));
    } else {
      const fs::path bin = build_job(c, p, j, staged.dir());
      std::cout << std::flush;
      run_simulator({bin.string(), "run", "--out", dir.string(), "--integrator", c.integrator, "--log-stride",
                     std::to_string(p.log_stride)});
    }
    write_law_files(dir, j);
    OutputSection s;  // the plots beside the metrics
    for (size_t k = 0; k < runs; ++k) {
      const fs::path csv = dir / fmt::format("run_{}.csv", k);
      if (fs::exists(csv)) write_run_plot(csv.string(), (dir / fmt::format("run_{}.svg", k)).string(), p.a.sys, radius);
    }
  }
  check_interrupt();
  if (c.method == "all") write_all_summary(p, staged.dir());
  carry_over(p, staged.dir(), false);
  write_report(c, p, staged.dir());
  check_interrupt();
  commit(p, staged, c.quiet);
  if (!c.quiet)
    std::cerr << fmt::format("nhgen: {}/report.html (open it in a browser), summary.json, run_<k>.csv, law.txt{}\n", c.out,
                             c.method == "all" ? "; one folder per method" : "");
  return 0;
}

// `sweep --ranks N`: mpirun and nhgen's MPI build, or a refusal at the option.
std::vector<std::string> mpi_launcher(const SimCommand& c) {
  if (c.ranks <= 0) return {};
  const MpiBuild mpi = mpi_build();
  if (mpi.library.empty())
    throw SpecError({c.spec, 1, 1}, "--ranks",
                    "this nhgen was built without MPI (install libopenmpi-dev and openmpi-bin, then rebuild nhgen)");
  const std::string mpirun = find_mpirun(mpi);
  if (mpirun.empty()) throw SpecError({c.spec, 1, 1}, "--ranks", "mpirun not found (Debian: apt-get install openmpi-bin)");
  // More ranks than Open MPI's slots is allowed (slower, never wrong): its slots are
  // the cores hwloc sees, which in a VM or container may be fewer than the CPUs.
  // Open MPI refuses to run as root without the flag.
  std::vector<std::string> l = {mpirun, "-n", std::to_string(c.ranks), "--oversubscribe"};
  if (::geteuid() == 0) l.push_back("--allow-run-as-root");
  return l;
}

int sweep_command(const SimCommand& c) {
  const std::vector<std::string> launcher = mpi_launcher(c);  // refused before any work
  Prepared p = prepare(c, true);
  StagedOutput staged(p.target);
  // The samples stream to a journal beside DIR, outside the staged folder, so an
  // interrupted sweep keeps them for --resume; a complete one removes it.
  const fs::path journals = p.target.sibling("nhgen-sweep");
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  const int ranks = std::max(1, c.ranks);
  // threads per rank: the cores shared out (each rank at least one)
  const int threads = c.threads > 0 ? c.threads : static_cast<int>(std::max(1u, cores / static_cast<unsigned>(ranks)));
  try {
    for (const auto& j : p.jobs) {
      const fs::path bin = build_job(c, p, j, staged.dir(), true);
      const fs::path journal = journals / (j.folder.empty() ? "sweep" : j.folder);
      std::vector<std::string> args = launcher;
      // the journal stays until DIR is complete: an interrupt after one method of
      // --method all finished must not run that method again
      args.insert(args.end(), {bin.string(), "sweep", "--out", (staged.dir() / j.folder).string(), "--integrator",
                               c.integrator, "--journal", journal.string(), "--keep-journal", "--threads",
                               std::to_string(threads)});
      if (c.samples > 0) args.insert(args.end(), {"--samples", std::to_string(c.samples)});
      if (c.seed >= 0) args.insert(args.end(), {"--seed", std::to_string(c.seed)});
      if (c.quiet) args.push_back("--no-progress");
      if (c.resume) args.push_back("--resume");
      if (!j.folder.empty()) std::cout << j.folder << ": ";
      std::cout << std::flush;
      run_simulator(args);
      write_law_files(staged.dir() / j.folder, j);
    }
    carry_over(p, staged.dir(), true);
    write_report(c, p, staged.dir());
    check_interrupt();
    commit(p, staged, c.quiet);
  } catch (const Interrupted&) {
    std::error_code ec;
    if (fs::exists(journals, ec))
      std::cerr << fmt::format("nhgen: the finished samples are kept in {}: the same command with --resume goes on\n",
                               journals.string());
    throw;
  }
  {
    OutputSection s;  // DIR is complete: the samples are in it
    std::error_code ec;
    fs::remove_all(journals, ec);
  }
  return 0;
}

}  // namespace nhgen
