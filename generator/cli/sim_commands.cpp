#include "cli/sim_commands.h"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <thread>

#include "algebra/expr_printer.h"
#include "cli/pipeline.h"
#include "cli/run_plots.h"
#include "synthesis/law_report.h"
#include "emit/units.h"
#include "spec/spec_error.h"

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

// Each file is written beside its target and renamed into place, so a reader
// never sees half a file; everything is rendered before the first write.
void write_atomically(const fs::path& path, const std::string& text) {
  fs::path tmp = path;
  tmp += fmt::format(".tmp{}", ::getpid());
  std::ofstream out(tmp, std::ios::binary);
  out << text;
  out.close();  // a failed flush must not be renamed into place
  if (!out) {
    std::error_code ec;
    fs::remove(tmp, ec);
    throw fs::filesystem_error("cannot write", tmp, std::make_error_code(std::errc::io_error));
  }
  fs::rename(tmp, path);
}

std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

struct Emitted {
  std::vector<EmittedFile> files;
  std::string system;
  System sys;
  std::string law_text, law_json;
};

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
  fs::create_directories(dir);
  for (const auto& f : files) write_atomically(dir / f.name, f.text);
}

// Compiles main.cpp once per content hash of the emitted files and the command.
fs::path build_simulator(const fs::path& code_dir, const std::vector<EmittedFile>& files, bool adaptive,
                         bool quiet) {
  const char* cxx_env = std::getenv("CXX");
  const std::string cxx = cxx_env && *cxx_env ? cxx_env : "c++";
  const fs::path runtime = fs::path(nhgen_home()) / "runtime";
  // Boost.Odeint only when the adaptive integrator is asked for: it is half the compile time
  const std::string flags = std::string("-std=c++17 -O2 -DNDEBUG -pthread") + (adaptive ? "" : " -DNHGEN_NO_ODEINT");
  // the key: compiler, flags, every runtime header and every emitted file
  std::string all = cxx + '\0' + flags;
  std::vector<fs::path> headers;
  for (const auto& h : fs::directory_iterator(runtime / "nhgen")) headers.push_back(h.path());
  std::sort(headers.begin(), headers.end());
  for (const auto& h : headers) all += h.filename().string() + '\0' + read_file(h.string());
  for (const auto& f : files) all += f.name + '\0' + f.text;
  const fs::path bin = code_dir / ("sim-" + content_hash(all));
  if (fs::exists(bin)) {
    if (!quiet) std::cerr << "nhgen: simulator up to date (" << bin.filename().string() << ")\n";
    return bin;
  }
  fs::path tmp = bin;
  tmp += fmt::format(".tmp{}", ::getpid());
  std::string cmd = fmt::format("{} {} -I{} -I{} -I/usr/include/eigen3 {} -o {}", cxx, flags,
                                shell_quote(code_dir.string()), shell_quote(runtime.string()),
                                shell_quote((code_dir / "main.cpp").string()), shell_quote(tmp.string()));
  if (!quiet) std::cerr << "nhgen: compiling the simulator\n";
  if (std::system(cmd.c_str()) != 0) {
    fs::remove(tmp);
    throw std::runtime_error("compiling the generated simulator failed: " + cmd);
  }
  fs::rename(tmp, bin);
  return bin;
}

int run_simulator(const fs::path& bin, const std::string& args) {
  std::string cmd = shell_quote(bin.string()) + " " + args;
  int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : 3;
}

}  // namespace

int generate_command(const SimCommand& c) {
  Emitted e = emit_for(c, c.out);
  write_all(c.out, e.files);
  std::cout << fmt::format("nhgen: wrote {} files for {} to {}\n", e.files.size(), e.system, c.out);
  return 0;
}

namespace {

fs::path prepare(const SimCommand& c, Emitted& e, bool needs_box) {
  const fs::path code = fs::path(c.out) / "code";
  e = emit_for(c, code);  // a bad spec fails here, before anything is written
  const auto& sim = e.sys.simulation;
  if (needs_box && (!sim || !sim->sweep || sim->sweep->box.empty()))
    throw SpecError({e.sys.source_file, 0, 0}, "simulation.sweep.box",
                    "a sweep needs simulation.sweep.box (the ranges of the initial conditions to sample)");
  // rewrite only what changed, so timestamps stay meaningful
  std::vector<EmittedFile> changed;
  for (const auto& f : e.files)
    if (!fs::exists(code / f.name) || read_file((code / f.name).string()) != f.text) changed.push_back(f);
  write_all(code, changed);
  return build_simulator(code, e.files, c.integrator == "adaptive", c.quiet);
}

}  // namespace

int run_command(const SimCommand& c) {
  Emitted e;
  fs::path bin = prepare(c, e, false);
  int rc = run_simulator(bin, fmt::format("run --out {} --integrator {}", shell_quote(c.out), c.integrator));
  if (rc != 0) throw std::runtime_error(fmt::format("the generated simulator failed (exit status {})", rc));
  // the equations and plots beside the metrics
  write_atomically(fs::path(c.out) / "law.txt", e.law_text);
  write_atomically(fs::path(c.out) / "law.json", e.law_json);
  const double radius = e.sys.simulation ? e.sys.simulation->success_radius : 1e-2;
  const size_t runs = e.sys.simulation ? e.sys.simulation->initial_conditions.size() : 0;
  for (size_t k = 0; k < runs; ++k) {
    const fs::path csv = fs::path(c.out) / fmt::format("run_{}.csv", k);
    if (fs::exists(csv)) write_run_plot(csv.string(), (fs::path(c.out) / fmt::format("run_{}.svg", k)).string(), e.sys, radius);
  }
  if (!c.quiet)
    std::cerr << fmt::format("nhgen: {}/summary.json, run_<k>.csv and run_<k>.svg (plots), law.txt (the equations)\n",
                             c.out);
  return 0;
}

int sweep_command(const SimCommand& c) {
  Emitted e;
  fs::path bin = prepare(c, e, true);
  std::string args = fmt::format("sweep --out {} --integrator {}", shell_quote(c.out), c.integrator);
  if (c.samples > 0) args += fmt::format(" --samples {}", c.samples);
  args += fmt::format(" --threads {}", c.threads > 0 ? c.threads : std::max(1u, std::thread::hardware_concurrency()));
  if (c.seed >= 0) args += fmt::format(" --seed {}", c.seed);
  if (c.quiet) args += " --no-progress";
  int rc = run_simulator(bin, args);
  if (rc != 0) throw std::runtime_error(fmt::format("the generated simulator failed (exit status {})", rc));
  return 0;
}

}  // namespace nhgen
