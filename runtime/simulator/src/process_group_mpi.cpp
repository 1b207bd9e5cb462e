// nhgen simulator: the ranks of an MPI job (nhgen_sim/process_group.hpp), for nhgen_simulator_mpi.
// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the nhgen authors. MIT licence: free to use, copy, modify and
// distribute, provided this notice is kept; no warranty. Full text: runtime/LICENSE.
//
// A sweep communicates little: the finished-chunk map of a resumed sweep
// (rank 0 to all, a byte per chunk) and each rank's tally at the end (a few
// kilobytes, to rank 0). Samples never travel: each rank derives its own from
// (seed, index) and streams them to its own part of the journal. A rank that
// cannot go on where the others wait in a collective aborts the job (MPI_Abort)
// rather than leave them waiting.
#include <mpi.h>

#include <climits>
#include <cstdio>
#include <cstdlib>
#include <exception>

#include "nhgen_sim/process_group.hpp"

namespace nhgen {

namespace {

class MpiProcesses : public ProcessGroup {
 public:
  MpiProcesses(int& argc, char**& argv) {
    int provided = 0;
    MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
  }
  // Leaving by an exception the other ranks do not know of would leave them
  // waiting in a collective forever: abort the whole job instead.
  ~MpiProcesses() override {
    if (std::uncaught_exceptions() > exceptions_) MPI_Abort(MPI_COMM_WORLD, 3);
    MPI_Finalize();
  }
  int rank() const override { return rank_; }
  int size() const override { return size_; }
  bool all(bool ok) override {
    int mine = ok ? 1 : 0, every = 0;
    MPI_Allreduce(&mine, &every, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
    return every == 1;
  }
  void broadcast(std::vector<char>& bytes) override {
    long long n = static_cast<long long>(bytes.size());
    MPI_Bcast(&n, 1, MPI_LONG_LONG, 0, MPI_COMM_WORLD);
    if (n > INT_MAX) fail("a broadcast of more than 2^31 bytes (the finished-chunk map)");
    bytes.resize(static_cast<std::size_t>(n));
    MPI_Bcast(bytes.data(), static_cast<int>(n), MPI_CHAR, 0, MPI_COMM_WORLD);
  }
  std::vector<std::vector<char>> gather(const std::vector<char>& bytes) override {
    if (bytes.size() > INT_MAX) fail("a rank's tally exceeds 2^31 bytes");
    int n = static_cast<int>(bytes.size());
    std::vector<int> sizes(rank_ == 0 ? static_cast<std::size_t>(size_) : 0), offsets;
    MPI_Gather(&n, 1, MPI_INT, sizes.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
    std::vector<char> all;
    if (rank_ == 0) {
      long long total = 0;
      for (int s : sizes) offsets.push_back(static_cast<int>(total)), total += s;
      if (total > INT_MAX) fail("the ranks' tallies exceed 2^31 bytes (fewer ranks, or a smaller --max-failures)");
      all.resize(static_cast<std::size_t>(total));
    }
    MPI_Gatherv(bytes.data(), n, MPI_CHAR, all.data(), sizes.data(), offsets.data(), MPI_CHAR, 0, MPI_COMM_WORLD);
    std::vector<std::vector<char>> out;
    for (std::size_t r = 0; r < sizes.size(); ++r)
      out.emplace_back(all.begin() + offsets[r], all.begin() + offsets[r] + sizes[r]);
    return out;
  }
  const char* kind() const override { return "MPI"; }

 private:
  int rank_ = 0, size_ = 1;
  int exceptions_ = std::uncaught_exceptions();
  // a limit one rank hits while the others wait in the collective: end them all
  [[noreturn]] void fail(const char* why) const {
    std::fprintf(stderr, "sim: rank %d: %s\n", rank_, why);
    MPI_Abort(MPI_COMM_WORLD, 3);
    std::abort();  // MPI_Abort does not return
  }
};

}  // namespace

std::unique_ptr<ProcessGroup> make_process_group(int& argc, char**& argv) {
  return std::make_unique<MpiProcesses>(argc, argv);
}

}  // namespace nhgen
