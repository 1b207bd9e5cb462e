// The simulator a spec's emitted code builds: its main.cpp compiled with $CXX
// (default c++) and linked with the precompiled simulator application
// (libnhgen_simulator.a), once per content hash of the compiler, the flags,
// the runtime headers, the library and every emitted file, against the
// runtime and the library of this nhgen (build/install_layout.h), never a
// path fixed at build time.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "build/output_folder.h"

namespace nhgen {

// $CXX split into words ("ccache g++" works as with a shell), else c++.
std::vector<std::string> compiler_command();

// The compile cache of DIR, .<name>.nhgen-cache beside it: sim-<hash>
// binaries compiled but not yet in a complete DIR (a run still going, or one
// that was interrupted or failed), and `lock`, held (flock) to look up or
// compile a binary and to put DIR in place. A commit removes the folder (its
// binary is then in DIR/code, where the next run finds it), so nothing stays
// beside DIR after a complete run. The lock file may be removed by its holder:
// a waiter checks that the file it locked is still the one at the path.
class CacheLock {
 public:
  CacheLock(const std::filesystem::path& cache, const std::string& waiting_message, bool quiet);
  ~CacheLock();
  CacheLock(const CacheLock&) = delete;
  CacheLock& operator=(const CacheLock&) = delete;
  // Removes the cache folder (lock included); the lock is held until destruction.
  void remove_cache();
  // The same when it holds no binary (a compile that failed or was interrupted).
  void remove_cache_if_empty();

 private:
  std::filesystem::path cache_;
  int fd_ = -1;
};

// The flags of the compile (C++17, -O1; -DNHGEN_NO_ODEINT unless adaptive).
std::vector<std::string> simulator_flags(bool adaptive);

// {"-I", dir, "-include", "nhgen_std.hpp"} when dir (precompiled_std_dir())
// holds a precompiled header the compile can use: the command is one word,
// found on PATH as the compiler compiler.txt names (its real path), and the
// flags are the ones recorded there (-DNHGEN_NO_ODEINT aside); else empty.
std::vector<std::string> precompiled_std_flags(const std::vector<std::string>& cxx,
                                               const std::vector<std::string>& flags,
                                               const std::filesystem::path& dir);

// The link flags nhgen's build recorded for the same compiler (compiler.txt's
// third line, e.g. -fuse-ld=gold, written only where a test link with them
// worked); empty for another compiler, a launcher, or none recorded.
std::vector<std::string> recorded_link_flags(const std::vector<std::string>& cxx, const std::filesystem::path& dir);

// sim-<hash>: the cache key of a compile, the content hash of the compiler
// command, the flags, every header of runtime/nhgen and runtime/nhgen_odeint,
// the library's bytes and every emitted file. Throws when the library is missing.
std::string simulator_name(const std::vector<std::string>& cxx, const std::vector<std::string>& flags,
                           const std::filesystem::path& runtime_include, const std::filesystem::path& library,
                           const std::vector<EmittedFile>& files);

// Compiles code_dir/main.cpp and links it with `library` (cached); returns
// the binary inside code_dir. `runtime_include`: the folder holding nhgen/*.hpp.
// `subfolder`: where code_dir's folder is inside DIR (a method's folder of
// `run --method all`), for the binary a complete DIR already holds.
// `link_after`: libraries linked after `library` (MPI's, for nhgen_simulator_mpi).
// `lanes`: a sweep's simulator, its samples in SIMD lanes (-DNHGEN_LANES and
// SLEEF), when nhgen has SLEEF (sleef_library()); else the same as without.
std::filesystem::path build_simulator(const OutputTarget& t, const std::filesystem::path& code_dir,
                                      const std::vector<EmittedFile>& files, const std::filesystem::path& runtime_include,
                                      const std::filesystem::path& library, bool adaptive, bool quiet,
                                      const std::filesystem::path& subfolder = {},
                                      const std::vector<std::string>& link_after = {}, bool lanes = false);

}  // namespace nhgen
