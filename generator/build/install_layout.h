// Where this nhgen's templates, runtime headers and simulator library are.
// Every path nhgen hands to a compiler or a renderer comes from here, so
// nothing else names a folder fixed at build time.
//
//   home: $NHGEN_HOME (a source tree or an install's share/nhgen) if set;
//     else <exe>/../share/nhgen when it is there (an install tree:
//     <prefix>/bin/nhgen); else the source tree nhgen was built from (the
//     build-tree fallback). The templates are <home>/templates.
//   runtime headers and the simulator application's sources: <home>/runtime
//     and <home>/runtime/simulator in a source tree; in an install
//     <prefix>/include (beside the headers of other packages) and
//     <home>/simulator.
//   the simulator library (libnhgen_simulator.a, runtime/simulator/): beside
//     the executable, <exe>/lib/nhgen/ (the build tree: build/nhgen and
//     build/lib/nhgen/), else <exe>/../lib/nhgen/ (an install tree); else the
//     archive this nhgen was built with (the build-tree fallback: a test
//     binary that links the stages, elsewhere in the build tree).
//   the report's plotting library (uPlot from npm, web/package-lock.json):
//     <exe>/report/ (the build tree), else <exe>/../share/nhgen/report/ (an
//     install), else <home>/report, else the build tree nhgen was built in.
// <exe> is the folder of the running executable (/proc/self/exe).
#pragma once
#include <filesystem>
#include <string>
#include <vector>

namespace nhgen {

std::string nhgen_home();
std::filesystem::path templates_dir();        // mustache templates of the emitted files
std::filesystem::path runtime_include_dir();  // holds nhgen/*.hpp and nhgen_odeint/ (what emitted code includes)
std::filesystem::path simulator_source_dir(); // the simulator application's CMakeLists.txt and sources
std::filesystem::path simulator_library();    // libnhgen_simulator.a, linked with each compiled main.cpp
// The standard headers of emitted code, precompiled by nhgen's build (GCC):
// <the library's folder>/pch with nhgen_std.hpp, nhgen_std.hpp.gch and
// compiler.txt (the compiler's real path, then the flags); empty when absent.
std::filesystem::path precompiled_std_dir();

// The MPI variant of the simulator application (nhgen sweep --ranks): empty
// library when nhgen was built without MPI.
struct MpiBuild {
  std::filesystem::path library;   // libnhgen_simulator_mpi.a
  std::vector<std::string> link;   // MPI's libraries, linked after it
  std::string mpiexec;             // the mpiexec/mpirun CMake found (empty: search PATH)
};
MpiBuild mpi_build();
// SLEEF's library, which a sweep's simulator links to step its samples in
// SIMD lanes (runtime/nhgen/simulate_lanes.hpp); empty when nhgen was built
// without it or it is gone.
std::filesystem::path sleef_library();
std::filesystem::path report_assets_dir();    // uPlot.iife.min.js, uPlot.min.css, LICENSE.uPlot

}  // namespace nhgen
