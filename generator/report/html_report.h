// report.html: one self-contained page a control engineer reads instead of
// writing a plotting script (docs/report.md). Tables and equations (MathML)
// are written here; the plots are drawn in the browser by report.js with
// uPlot, both inlined, from the data this writes into the page. Nothing is
// fetched when the page is viewed, and the same inputs give the same bytes.
#pragma once
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "report/analysis_report.h"
#include "synthesis/control_law.h"

namespace nhgen {

// One method's results, read from its output folder: summary.json and
// run_<k>.csv (nhgen run), sweep.json and sweep_samples.csv (nhgen sweep);
// either may be missing.
struct MethodResults {
  ControlLaw law;
  std::filesystem::path folder;
  std::string link_prefix;  // how the page links the folder's files ("" or "<method>/")
};

struct ReportInput {
  const Spec* sys = nullptr;
  const AnalysisReport* analysis = nullptr;
  std::vector<MethodResults> methods;  // empty: the analysis alone (nhgen analyze --html)
  // `--method all`: methods that apply but refused the spec, and why
  std::vector<std::pair<std::string, std::string>> not_run;
  std::string spec_name;               // the spec's file name, as shown
};

std::string html_report(const ReportInput& in);

}  // namespace nhgen
