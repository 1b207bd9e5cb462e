// The emitted C++ of one system: meta, plant (the real plant, perturbations
// included), transform (z = Phi(x), input maps both ways), controller (the
// ControlLaw as a digital controller), model (the bundle), the C ABI (c_api.h,
// c_api.cpp), optionally the Python module (python.cpp), plus main.cpp and
// CMakeLists.txt of a standalone simulator. Rendered through templates/;
// the same inputs always give byte-identical files.
#pragma once
#include <string>
#include <vector>

#include "spec/spec.h"
#include "synthesis/control_law.h"
#include "transform/chained_form.h"

namespace nhgen {

struct EmittedFile {
  std::string name;  // relative to the output directory
  std::string text;
};

struct EmitOptions {
  std::string templates_dir;  // the repository's templates/
  std::string runtime_dir;    // the runtime headers (nhgen/), as written into CMakeLists.txt (relative to the output dir, or absolute)
  std::string simulator_dir;  // the simulator application's sources, likewise (runtime/simulator in the source tree)
  bool python = false;        // also python.cpp, the pybind11 module
  std::string spec_text;      // hashed into every header
  std::string spec_name;      // file name shown in the headers
};

std::vector<EmittedFile> emit_system(const Spec& sys, const ChainedForm* chained, const ControlLaw& law,
                                     const EmitOptions& options);

// The namespace of the emitted code is nhgen_gen::<system_namespace(name)>:
// the system's name, or s_<name> when the name is reserved in C++
// (is_reserved_identifier in emit/cpp_printer.h: int, std, new, and, linux, ...).
// Two systems named `int` and `s_int` therefore share a namespace.
std::string system_namespace(const std::string& system_name);

// FNV-1a 64 of the text, as 16 hex digits.
std::string content_hash(const std::string& text);

}  // namespace nhgen
