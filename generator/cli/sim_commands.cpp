#include "cli/sim_commands.h"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <thread>

#include "algebra/work_limits.h"
#include "build/child_process.h"
#include "build/install_layout.h"
#include "build/output_folder.h"
#include "build/simulator_build.h"
#include "emit/units.h"
#include "report/law_report.h"
#include "report/run_plots.h"
#include "sim/simulation_plan.h"
#include "spec/spec_error.h"
#include "spec/spec_loader.h"
#include "synthesis/analysed_system.h"

namespace fs = std::filesystem;

namespace nhgen {
namespace {

struct Emitted {
  std::vector<EmittedFile> files;
  std::string system;
  System sys;
  std::string law_text, law_json;
};

// code_dir: where the files will finally be (the runtime path in CMakeLists.txt is relative to it).
Emitted emit_for(const SimCommand& c, const fs::path& code_dir) {
  AnalysedSystem p = analyse_system(c.spec);
  ControlLaw law = synthesize_law(p, c.method);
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
  return {emit_system(p.sys, p.chained ? &*p.chained : nullptr, law, o), p.sys.name, p.sys, law_text(p.sys, law),
          law_json(p.sys, law).dump(2) + "\n"};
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
  if (needs_box) check_sweep_box(p.e.sys);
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
  const fs::path bin = build_simulator(p.target, code, p.e.files, runtime_include_dir(), simulator_library(),
                                       c.integrator == "adaptive", c.quiet);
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
  const fs::path bin = build_simulator(p.target, code, p.e.files, runtime_include_dir(), simulator_library(),
                                       c.integrator == "adaptive", c.quiet);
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
