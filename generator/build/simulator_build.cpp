#include "build/simulator_build.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "build/child_process.h"
#include "build/install_layout.h"

namespace fs = std::filesystem;

namespace nhgen {

std::vector<std::string> compiler_command() {
  const char* env = std::getenv("CXX");
  std::vector<std::string> cmd;
  std::istringstream words(env && *env ? env : "c++");  // "ccache g++" works as with a shell
  for (std::string w; words >> w;) cmd.push_back(w);
  if (cmd.empty()) cmd.push_back("c++");
  return cmd;
}

CacheLock::CacheLock(const fs::path& cache, const std::string& waiting_message, bool quiet) : cache_(cache) {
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

CacheLock::~CacheLock() {
  if (fd_ >= 0) ::close(fd_);
}

void CacheLock::remove_cache() {
  std::error_code ec;
  fs::remove_all(cache_, ec);
}

void CacheLock::remove_cache_if_empty() {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(cache_, ec))
    if (e.path().filename() != "lock") return;
  remove_cache();
}

std::vector<std::string> simulator_flags(bool adaptive) {
  // Boost.Odeint only when the adaptive integrator is asked for: it is half the compile time.
  // No Eigen: the runtime and the emitted code use std::array only. The simulator
  // application (command line, sweeps, outputs) is not compiled here: it is the library.
  // -O1: the compile is 12-27 % shorter than at -O2 and the loops run as fast
  // (GCC 12, every example: the same steps/s within 10 %, most a little faster;
  // the same doubles, as no level reorders floating point; docs/performance.md).
  std::vector<std::string> flags = {"-std=c++17", "-O1", "-DNDEBUG", "-pthread"};
  if (!adaptive) flags.push_back("-DNHGEN_NO_ODEINT");
  return flags;
}

namespace {

// compiler.txt of nhgen's build: the compiler's real path, the flags the
// standard headers were precompiled with and (optional) the link flags the
// build found to work with that compiler. The lines, when the compile command
// is that compiler (one word found on PATH).
std::optional<std::vector<std::string>> recorded_compile(const std::vector<std::string>& cxx, const fs::path& dir) {
  if (dir.empty() || cxx.size() != 1) return std::nullopt;
  std::ifstream in(dir / "compiler.txt");
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  if (lines.size() < 2) return std::nullopt;
  const fs::path found = find_command(cxx[0]);
  std::error_code ec;
  if (found.empty() || fs::canonical(found, ec) != fs::path(lines[0]) || ec) return std::nullopt;
  return lines;
}

}  // namespace

std::vector<std::string> precompiled_std_flags(const std::vector<std::string>& cxx,
                                               const std::vector<std::string>& flags, const fs::path& dir) {
  const auto recorded = recorded_compile(cxx, dir);
  if (!recorded) return {};
  std::string mine;
  for (const std::string& f : flags)
    if (f != "-DNHGEN_NO_ODEINT") mine += (mine.empty() ? "" : " ") + f;
  if (mine != (*recorded)[1]) return {};
  return {"-I", dir.string(), "-include", "nhgen_std.hpp"};
}

std::vector<std::string> recorded_link_flags(const std::vector<std::string>& cxx, const fs::path& dir) {
  const auto recorded = recorded_compile(cxx, dir);
  std::vector<std::string> words;
  if (!recorded || recorded->size() < 3) return words;
  std::istringstream in((*recorded)[2]);
  for (std::string w; in >> w;) words.push_back(w);
  return words;
}

std::string simulator_name(const std::vector<std::string>& cxx, const std::vector<std::string>& flags,
                           const fs::path& runtime, const fs::path& library, const std::vector<EmittedFile>& files) {
  std::error_code lib_ec;
  if (!fs::is_regular_file(library, lib_ec))
    throw std::runtime_error(fmt::format("the simulator library {} is missing (build the target nhgen_simulator)",
                                         library.string()));
  // the key: compiler, flags, every runtime header, the library and every emitted file
  std::string all;
  for (const auto& w : cxx) all += (all.empty() ? "" : " ") + w;
  all += '\0';
  for (size_t k = 0; k < flags.size(); ++k) all += (k ? " " : "") + flags[k];
  std::vector<fs::path> headers;
  for (const char* dir : {"nhgen", "nhgen_odeint"}) {
    std::error_code dir_ec;  // a folder that is not there has no headers to key
    for (const auto& h : fs::directory_iterator(runtime / dir, dir_ec)) headers.push_back(h.path());
  }
  std::sort(headers.begin(), headers.end());
  for (const auto& h : headers)
    all += h.parent_path().filename().string() + "/" + h.filename().string() + '\0' + read_file(h.string());
  // the library by content: a rebuilt nhgen_simulator recompiles
  all += std::string("libnhgen_simulator.a") + '\0' + read_file(library.string());
  for (const auto& f : files) all += f.name + '\0' + f.text;
  return "sim-" + content_hash(all);
}

fs::path build_simulator(const OutputTarget& t, const fs::path& code_dir, const std::vector<EmittedFile>& files,
                         const fs::path& runtime, const fs::path& library, bool adaptive, bool quiet,
                         const fs::path& subfolder, const std::vector<std::string>& link_after_library,
                         bool lanes) {
  const std::vector<std::string> cxx = compiler_command();
  std::vector<std::string> flags = simulator_flags(adaptive);
  std::vector<std::string> link_after = link_after_library;
  const fs::path sleef = lanes ? sleef_library() : fs::path();
  if (!sleef.empty()) {
    // The lanes' code needs -O3 to keep its vectors in registers (the car's
    // sweep: 1.64 s at -O3, 2.03 s at -O1; the same doubles at any level, none
    // reorders them). Without the precompiled header, which was built at -O1:
    // GCC 12 crashes on it at -O3.
    std::replace(flags.begin(), flags.end(), std::string("-O1"), std::string("-O3"));
    flags.push_back("-DNHGEN_LANES");
    // the lanes round as the scalar code: GCC would contract a*b + c into an
    // FMA in the AVX-512 kernel (its default, even at -std=c++17), never in
    // the scalar code built for baseline x86-64
    flags.push_back("-ffp-contract=off");
    // GCC notes once per unit that AVX arguments pass differently than without
    // AVX; only the target kernels pass them (nhgen/lanes.hpp)
    flags.push_back("-Wno-psabi");
    link_after.push_back(sleef.string());
  } else {
    // the standard headers precompiled by nhgen's build, when this compile can use them
    const std::vector<std::string> pch = precompiled_std_flags(cxx, flags, precompiled_std_dir());
    flags.insert(flags.end(), pch.begin(), pch.end());
  }
  // and the faster linker the build found for this compiler (gold: a third of ld's time)
  const std::vector<std::string> link = recorded_link_flags(cxx, precompiled_std_dir());
  flags.insert(flags.end(), link.begin(), link.end());
  std::vector<std::string> key_flags = flags;  // MPI's libraries are part of what was built
  key_flags.insert(key_flags.end(), link_after.begin(), link_after.end());
  const std::string name = simulator_name(cxx, key_flags, runtime, library, files);
  const fs::path cache = t.sibling("nhgen-cache");
  const fs::path cached = cache / name, in_dir = t.final / subfolder / "code" / name, bin = code_dir / name;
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
                                 (code_dir / "main.cpp").string(), library.string()})
      cmd.push_back(a);
    cmd.insert(cmd.end(), link_after.begin(), link_after.end());
    cmd.insert(cmd.end(), {"-o", tmp.path().string()});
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

}  // namespace nhgen
