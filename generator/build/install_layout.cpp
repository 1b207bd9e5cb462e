#include "build/install_layout.h"

#include <cstdlib>
#include <system_error>

namespace fs = std::filesystem;

namespace nhgen {
namespace {

constexpr const char* kSimulatorLibrary = "libnhgen_simulator.a";

// The folder of the running executable (empty when /proc/self/exe is not readable).
fs::path exe_dir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path() : exe.parent_path();
}

}  // namespace

std::string nhgen_home() {
  const char* env = std::getenv("NHGEN_HOME");
  if (env && *env) return env;
  const fs::path exe = exe_dir();
  std::error_code ec;
  if (!exe.empty() && fs::is_directory(exe / ".." / "share" / "nhgen" / "templates", ec))
    return (exe / ".." / "share" / "nhgen").lexically_normal().string();
  return NHGEN_SOURCE_DIR;
}

fs::path templates_dir() { return fs::path(nhgen_home()) / "templates"; }

namespace {

// A source tree holds runtime/ itself; an install's share/nhgen does not.
bool is_source_tree(const fs::path& home) {
  std::error_code ec;
  return fs::is_regular_file(home / "runtime" / "nhgen" / "simulate.hpp", ec);
}

}  // namespace

fs::path runtime_include_dir() {
  const fs::path home = nhgen_home();
  return is_source_tree(home) ? home / "runtime" : (home / ".." / ".." / "include").lexically_normal();
}

fs::path simulator_source_dir() {
  const fs::path home = nhgen_home();
  return is_source_tree(home) ? home / "runtime" / "simulator" : home / "simulator";
}

namespace {
// name beside the executable (build/lib/nhgen/) or in <prefix>/lib/nhgen/, else the build's path
fs::path library_named(const char* name, const char* built) {
  const fs::path exe = exe_dir();
  std::error_code ec;
  if (!exe.empty())
    for (const fs::path& p : {exe / "lib" / "nhgen" / name, exe / ".." / "lib" / "nhgen" / name})
      if (fs::is_regular_file(p, ec)) return p.lexically_normal();
  return built;
}
}  // namespace

fs::path simulator_library() { return library_named(kSimulatorLibrary, NHGEN_SIMULATOR_LIBRARY); }

fs::path precompiled_std_dir() {
  const fs::path dir = simulator_library().parent_path() / "pch";
  std::error_code ec;
  for (const char* f : {"nhgen_std.hpp", "nhgen_std.hpp.gch", "compiler.txt"})
    if (!fs::is_regular_file(dir / f, ec)) return {};
  return dir;
}

MpiBuild mpi_build() {
  MpiBuild m;
#ifdef NHGEN_SIMULATOR_MPI_LIBRARY
  m.library = library_named("libnhgen_simulator_mpi.a", NHGEN_SIMULATOR_MPI_LIBRARY);
  const std::string libs = NHGEN_MPI_LINK;
  for (size_t start = 0; start < libs.size();) {
    const size_t semi = libs.find('|', start);  // CMake joined them with |
    const std::string lib = libs.substr(start, semi == std::string::npos ? std::string::npos : semi - start);
    if (!lib.empty()) m.link.push_back(lib);
    if (semi == std::string::npos) break;
    start = semi + 1;
  }
  m.mpiexec = NHGEN_MPIEXEC;
#endif
  return m;
}

fs::path sleef_library() {
#ifdef NHGEN_SLEEF_LIBRARY
  std::error_code ec;
  if (fs::exists(NHGEN_SLEEF_LIBRARY, ec)) return NHGEN_SLEEF_LIBRARY;
#endif
  return {};
}

fs::path report_assets_dir() {
  const fs::path exe = exe_dir();
  std::error_code ec;
  constexpr const char* kPlotLibrary = "uPlot.iife.min.js";
  if (!exe.empty())
    for (const fs::path& p : {exe / "report", exe / ".." / "share" / "nhgen" / "report"})
      if (fs::is_regular_file(p / kPlotLibrary, ec)) return p.lexically_normal();
  const fs::path home = fs::path(nhgen_home()) / "report";
  if (fs::is_regular_file(home / kPlotLibrary, ec)) return home;
  return NHGEN_REPORT_ASSETS_DIR;
}

}  // namespace nhgen
