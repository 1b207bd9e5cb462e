// nhgen: one YAML spec of a nonholonomic system in, exact analysis out.
// Exit status: 0 done, 2 bad input (spec or command line), 3 internal error.
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <iostream>

#include "analysis/constraints.h"
#include "analysis/larc.h"
#include "analysis/report.h"
#include "cli/pipeline.h"
#include "synthesis/law_report.h"
#include "synthesis/method.h"
#include "spec/spec_loader.h"
#include "transform/chained_form.h"

namespace {

int analyze(const std::string& path, bool json, bool find_chained, const nhgen::LarcOptions& opt) {
  nhgen::System sys = nhgen::load_system(path);
  nhgen::AnalysisReport report;
  if (sys.from_constraints) {
    sys = nhgen::with_admissible_fields(sys);
    report.constraints = nhgen::check_constraints(sys);
  }
  // a proposed chained form that fails is a spec error: checked before any output
  if (sys.chained_form) report.chained = nhgen::build_chained_form(sys, *sys.chained_form);
  report.larc = nhgen::check_larc(sys, opt);
  if (find_chained) report.candidates = nhgen::find_chained_forms(sys);
  std::cout << (json ? nhgen::json_report(sys, report) : nhgen::text_report(sys, report));
  return 0;
}

int chained(const std::string& path, bool json) {
  nhgen::System sys = nhgen::load_system(path);
  if (!sys.chained_form)
    throw nhgen::SpecError({path, 0, 0}, "chained_form",
                           "the spec has no chained_form (use 'nhgen analyze --find-chained' to search for one)");
  nhgen::AnalysisReport report;
  report.chained = nhgen::build_chained_form(sys, *sys.chained_form);
  std::cout << (json ? nhgen::json_chained(sys, *report.chained) : nhgen::text_chained(sys, *report.chained));
  return 0;
}

int synthesize(const std::string& path, const std::string& method, bool json) {
  nhgen::Pipeline p = nhgen::analyse_for_synthesis(path);
  if (method == "list") {
    nhgen::SynthesisInput in{p.sys, p.larc, p.chained ? &*p.chained : nullptr,
                             p.sys.controller ? *p.sys.controller : nhgen::ControllerSpec{}};
    std::cout << (json ? nhgen::methods_json(in).dump(2) + "\n" : nhgen::methods_text(in));
    return 0;
  }
  nhgen::ControlLaw law = nhgen::synthesize_law(p, method);
  std::cout << (json ? nhgen::law_json(p.sys, law).dump(2) + "\n" : nhgen::law_text(p.sys, law));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"nhgen: exact analysis, chained forms and controllers for nonholonomic systems"};
  app.set_version_flag("--version", std::string("nhgen ") + NHGEN_VERSION);
  app.require_subcommand(1);

  std::string spec;
  bool json = false, find_chained = false;
  nhgen::LarcOptions opt;
  CLI::App* an = app.add_subcommand("analyze", "Lie brackets, LARC / accessibility rank, singular set");
  an->add_option("spec", spec, "the system's YAML spec")->required();
  an->add_flag("--json", json, "one JSON object on stdout");
  an->add_option("--depth", opt.max_depth, "maximum bracket depth (default: n, at most 12)")->check(CLI::Range(1, 20));
  an->add_option("--samples", opt.samples, "domain samples for the numerical backing")->check(CLI::Range(0, 10000000));
  an->add_option("--seed", opt.seed, "seed of every random choice (reported)");
  an->add_flag("--find-chained", find_chained, "try every state as generator and chain end of a chained form");

  bool chained_json = false;
  CLI::App* ch = app.add_subcommand("chained", "only the chained form: coordinates, input maps, proof, singular set");
  ch->add_option("spec", spec, "the system's YAML spec")->required();
  ch->add_flag("--json", chained_json, "one JSON object on stdout");

  std::string method;
  bool synth_json = false;
  CLI::App* sy = app.add_subcommand("synthesize", "the control law: inputs, internal states, modes, gains, certificates");
  sy->add_option("spec", spec, "the system's YAML spec")->required();
  sy->add_option("--method", method, "a method name, or 'list' for the methods that apply (default: the spec's, "
                                     "else the documented default)");
  sy->add_flag("--json", synth_json, "one JSON object on stdout");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int rc = app.exit(e);
    return rc == 0 ? 0 : 2;
  }
  try {
    if (*an) return analyze(spec, json, find_chained, opt);
    if (*ch) return chained(spec, chained_json);
    if (*sy) return synthesize(spec, method, synth_json);
  } catch (const nhgen::SpecError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const nhgen::InternalError& e) {
    std::cerr << "nhgen: " << e.what() << "\n";
    return 3;
  } catch (const std::exception& e) {
    std::cerr << "nhgen: internal error: " << e.what() << "\n";
    return 3;
  }
  return 0;
}
