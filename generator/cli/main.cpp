// nhgen: one YAML spec of a nonholonomic system in, exact analysis out.
// Exit status: 0 done, 2 bad input (spec or command line), 3 internal error.
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <filesystem>
#include <iostream>

#include "analysis/constraints.h"
#include "analysis/larc.h"
#include "algebra/work_limits.h"
#include "report/analysis_report.h"
#include "build/child_process.h"
#include "synthesis/analysed_system.h"
#include "cli/sim_commands.h"
#include "emit/units.h"
#include "report/html_report.h"
#include "report/law_report.h"
#include "build/output_folder.h"
#include "synthesis/method.h"
#include "spec/spec_loader.h"
#include "transform/chained_form.h"

namespace {

int analyze(const std::string& path, bool json, bool find_chained, const nhgen::LarcOptions& opt,
            const std::string& html) {
  // --html replaces only a page of nhgen's, checked before any work
  std::error_code ec;
  if (!html.empty() && std::filesystem::is_directory(html, ec))
    throw nhgen::OutputError(fmt::format("--html {}: is a folder; expected a file name", html), html);
  if (!html.empty() && std::filesystem::exists(html, ec) && !nhgen::is_nhgen_page(html))
    throw nhgen::OutputError(fmt::format("--html {}: exists and is not a page nhgen wrote; choose a new file name", html),
                             html);
  nhgen::Spec sys = nhgen::load_system(path);
  nhgen::AnalysisReport report;
  if (sys.from_constraints) {
    report.constraints = nhgen::check_constraints(sys, opt.seed);
  }
  // a proposed chained form that fails is a spec error: checked before any output
  if (sys.chained_form) {
    nhgen::WorkStep step("the chained form");
    report.chained = nhgen::build_chained_form(sys, *sys.chained_form, opt.seed);
  }
  {
    nhgen::WorkStep step("the LARC check");
    report.larc = nhgen::check_larc(sys, opt);
  }
  if (find_chained) {
    nhgen::WorkStep step("the search for chained forms");
    report.candidates = nhgen::find_chained_forms(sys, opt.seed);
  }
  nhgen::end_symbolic_work();
  std::cout << (json ? nhgen::json_report(sys, report) : nhgen::text_report(sys, report)) << std::flush;
  if (!html.empty()) {  // the analysis part of report.html, written whole or not at all
    nhgen::ReportInput in;
    in.sys = &sys;
    in.analysis = &report;
    in.spec_name = std::filesystem::path(path).filename().string();
    nhgen::write_file_atomically(html, nhgen::html_report(in));
  }
  return 0;
}

int chained(const std::string& path, bool json) {
  nhgen::Spec sys = nhgen::load_system(path);
  if (!sys.chained_form)
    throw nhgen::SpecError({path, 1, 1}, "chained_form",
                           "the spec has no chained_form (use 'nhgen analyze --find-chained' to search for one)");
  nhgen::AnalysisReport report;
  nhgen::WorkStep step("the chained form");
  report.chained = nhgen::build_chained_form(sys, *sys.chained_form);
  nhgen::end_symbolic_work();
  std::cout << (json ? nhgen::json_chained(sys, *report.chained) : nhgen::text_chained(sys, *report.chained));
  return 0;
}

int synthesize(const std::string& path, const std::string& method, bool json) {
  nhgen::AnalysedSystem p = nhgen::analyse_system(path);
  if (method == "list") {
    nhgen::SynthesisInput in{p.sys, p.larc, p.chained ? &*p.chained : nullptr,
                             p.sys.controller ? *p.sys.controller : nhgen::ControllerSpec{}};
    std::cout << (json ? nhgen::methods_json(in).dump(2) + "\n" : nhgen::methods_text(in));
    return 0;
  }
  nhgen::ControlLaw law = nhgen::synthesize_law(p, method);
  nhgen::end_symbolic_work();
  std::cout << (json ? nhgen::law_json(p.sys, law).dump(2) + "\n" : nhgen::law_text(p.sys, law));
  return 0;
}

}  // namespace

// One line on stderr and the exit status for whatever ended a command
// (docs/reliability.md); called from a catch block.
// The namespace and include folder of the system's generated code (what
// nhgen_generate() needs before the build, cmake/nhgenGenerate.cmake).
int print_name(const std::string& path) {
  std::cout << nhgen::system_namespace(nhgen::load_system(path).name) << "\n";
  return 0;
}

int report_failure() {
  nhgen::end_symbolic_work();  // reported once: the watchdog stands down
  try {
    throw;
  } catch (const nhgen::Interrupted& e) {
    std::cerr << "nhgen: interrupted\n";
    return e.exit_status();
  } catch (const nhgen::SpecError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const nhgen::SimulatorRefused&) {
    return 2;  // the simulator said why
  } catch (const std::filesystem::filesystem_error& e) {
    std::cerr << "nhgen: " << e.what() << "\n";  // an output path the user gave
    return 2;
  } catch (const nhgen::WorkLimitError& e) {
    std::cerr << "nhgen: error: " << e.what() << "\n";
    return nhgen::kExitWorkLimit;
  } catch (const nhgen::InternalError& e) {
    std::cerr << "nhgen: " << e.what() << "\n";
    return 3;
  } catch (const std::exception& e) {
    std::cerr << "nhgen: internal error: " << e.what() << "\n";
    return 3;
  }
}

namespace {

// What the command line sets: every subcommand's options, and which one ran.
struct CommandLine {
  std::string spec, method, html;
  bool json = false, find_chained = false, chained_json = false, synth_json = false;
  nhgen::LarcOptions opt;
  nhgen::SimCommand gen, run, sweep;
  CLI::App *an = nullptr, *ch = nullptr, *sy = nullptr, *ge = nullptr, *na = nullptr, *ru = nullptr, *sw = nullptr;
};

// analyze, chained and synthesize
void add_analysis_commands(CLI::App& app, CommandLine& o) {
  o.an = app.add_subcommand("analyze", "Lie brackets, LARC / accessibility rank, singular set");
  o.an->add_option("spec", o.spec, "the system's YAML spec")->required();
  o.an->add_flag("--json", o.json, "one JSON object on stdout");
  o.an->add_option("--depth", o.opt.max_depth, "maximum bracket depth, and the bound of the deeper search on singular factors and rest points "
                                      "(default: n for the generic rank, deepening up to min(n + 4, 12))")->check(CLI::Range(1, 20));
  o.an->add_option("--samples", o.opt.samples, "domain samples for the numerical backing")->check(CLI::Range(0, 10000000));
  o.an->add_option("--seed", o.opt.seed, "seed of every random choice (reported)");
  o.an->add_flag("--find-chained", o.find_chained, "try every state as generator and chain end of a chained form");
  o.an->add_option("--html", o.html, "also write the analysis as a self-contained HTML page (docs/report.md)");

  o.ch = app.add_subcommand("chained", "only the chained form: coordinates, input maps, proof, singular set");
  o.ch->add_option("spec", o.spec, "the system's YAML spec")->required();
  o.ch->add_flag("--json", o.chained_json, "one JSON object on stdout");

  o.sy = app.add_subcommand("synthesize", "the control law: inputs, internal states, modes, gains, certificates");
  o.sy->add_option("spec", o.spec, "the system's YAML spec")->required();
  o.sy->add_option("--method", o.method, "a method name, or 'list' for the methods that apply (default: the spec's, "
                                     "else the documented default)");
  o.sy->add_flag("--json", o.synth_json, "one JSON object on stdout");

}

// generate, name, run and sweep
void add_simulation_commands(CLI::App& app, CommandLine& o) {
  o.ge = app.add_subcommand("generate", "emit the C++ of a system: plant, transform, controller, meta, "
                                                "and a standalone simulator (main.cpp, CMakeLists.txt)");
  o.ge->add_option("spec", o.gen.spec, "the system's YAML spec")->required();
  o.ge->add_option("-o,--out", o.gen.out, "output directory")->required();
  o.ge->add_option("--method", o.gen.method, "control method (default: the spec's, else the documented default)");
  o.ge->add_option("--runtime-dir", o.gen.runtime_dir, "path of the runtime written into CMakeLists.txt (default: "
                                                   "relative path from the output directory to nhgen's runtime/)");
  o.ge->add_flag("--python", o.gen.python, "also python.cpp, a pybind11 module (Controller, Plant, Transform, simulate)");
  o.na = app.add_subcommand("name", "print the system's name as generated code uses it: the namespace "
                                            "nhgen_gen::<name> and the include folder <name>/ (checks the spec)");
  o.na->add_option("spec", o.spec, "the system's YAML spec")->required();
  o.ru = app.add_subcommand("run", "generate, compile (cached) and simulate every initial condition of "
                                           "the spec on the real plant; writes DIR/summary.json and one CSV per run");
  o.ru->add_option("spec", o.run.spec, "the system's YAML spec")->required();
  o.ru->add_option("--out", o.run.out, "output directory")->required();
  o.ru->add_option("--method", o.run.method, "control method, or 'all': every method that applies, one folder each, "
                                         "compared in report.html");
  o.ru->add_option("--integrator", o.run.integrator, "rk4 (fixed step) or adaptive (Boost.Odeint)")
      ->check(CLI::IsMember({"rk4", "adaptive"}));
  o.ru->add_flag("--quiet", o.run.quiet, "no compiler chatter");
  o.ru->add_flag("--no-compile", o.run.no_compile, "a quick look without a C++ compiler: the law evaluated in this "
                                               "process (RK4, slower per step), the same files");
  o.sw = app.add_subcommand("sweep", "Monte Carlo over simulation.sweep.box: success rate with a 95% "
                                             "confidence interval and the failures' initial conditions");
  o.sw->add_option("spec", o.sweep.spec, "the system's YAML spec")->required();
  o.sw->add_option("--out", o.sweep.out, "output directory")->required();
  o.sw->add_option("--samples", o.sweep.samples, "number of samples (default: the spec's)")->check(CLI::Range(1L, 100000000L));
  o.sw->add_option("--threads", o.sweep.threads, "worker threads per process (default: the cores, shared out over the ranks)")->check(CLI::Range(1, 1024));
  o.sw->add_option("--seed", o.sweep.seed, "seed (default: the spec's)")->check(CLI::Range(0LL, 1LL << 62));
  o.sw->add_option("--method", o.sweep.method, "control method, or 'all' (one folder each)");
  o.sw->add_option("--integrator", o.sweep.integrator, "rk4 or adaptive")->check(CLI::IsMember({"rk4", "adaptive"}));
  o.sw->add_flag("--quiet", o.sweep.quiet, "no progress bar or compiler chatter");
  o.sw->add_option("--ranks", o.sweep.ranks, "MPI ranks: runs the simulator with mpirun -n N, the cores shared out "
                                         "as threads (default: no MPI)")->check(CLI::Range(1, 4096));
  o.sw->add_flag("--resume", o.sweep.resume, "go on from the samples an interrupted sweep into the same DIR finished");

}

}  // namespace

int main(int argc, char** argv) {
  nhgen::install_interrupt_handling();  // before any thread: SIGINT/SIGTERM reach children, exit 130/143
  CLI::App app{"nhgen: exact analysis, chained forms and controllers for nonholonomic systems"};
  app.set_version_flag("--version", std::string("nhgen ") + NHGEN_VERSION);
  app.require_subcommand(1);
  app.fallthrough();  // the global limits may follow the subcommand too
  nhgen::WorkLimits limits;
  app.add_option("--time-limit", limits.seconds, "seconds of symbolic work before nhgen gives up (0: no limit)")
      ->check(CLI::Range(0.0, 1e7));
  app.add_option("--max-nodes", limits.max_nodes, "largest expression (tree nodes) a symbolic step may build")
      ->check(CLI::Range(size_t{1000}, size_t{1} << 40));

  CommandLine o;
  add_analysis_commands(app, o);
  add_simulation_commands(app, o);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
    // one line, like every other refusal
    std::cerr << "nhgen: error: " << e.what() << " (see nhgen --help)\n";
    return 2;
  }
  nhgen::set_work_limits(limits);
  try {
    if (*o.an) return analyze(o.spec, o.json, o.find_chained, o.opt, o.html);
    if (*o.ch) return chained(o.spec, o.chained_json);
    if (*o.sy) return synthesize(o.spec, o.method, o.synth_json);
    if (*o.ge) return nhgen::generate_command(o.gen);
    if (*o.na) return print_name(o.spec);
    if (*o.ru) return nhgen::run_command(o.run);
    if (*o.sw) return nhgen::sweep_command(o.sweep);
  } catch (...) {
    return report_failure();
  }
  return 0;
}
