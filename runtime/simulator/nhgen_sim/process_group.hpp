// nhgen simulator: the processes one sweep runs on: this one alone, or the ranks of an MPI job.
// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the nhgen authors. MIT licence: free to use, copy, modify and
// distribute, provided this notice is kept; no warranty. Full text: runtime/LICENSE.
#pragma once
#include <memory>
#include <vector>

#include "nhgen_sim/sweep.hpp"

namespace nhgen {

/// What a sweep needs of its processes, all collective (every rank calls them
/// in the same order). A simulator linked with nhgen_simulator has one process
/// (src/process_group_single.cpp); linked with nhgen_simulator_mpi, the ranks of
/// the MPI job it was started in by mpirun or srun (src/process_group_mpi.cpp).
class ProcessGroup {
 public:
  virtual ~ProcessGroup() = default;
  virtual int rank() const = 0;
  virtual int size() const = 0;
  /// Whether every rank passed ok (a rank that failed makes all of them stop together).
  virtual bool all(bool ok) = 0;
  /// Rank 0's bytes, on every rank.
  virtual void broadcast(std::vector<char>& bytes) = 0;
  /// Every rank's bytes in rank order, on rank 0 (empty elsewhere).
  virtual std::vector<std::vector<char>> gather(const std::vector<char>& bytes) = 0;
  /// "MPI" or "one process", for messages.
  virtual const char* kind() const = 0;
  /// A dealer of `total` chunk positions over the ranks, asked `batch` at a time
  /// (collective: every rank calls it with the same total); null for one process,
  /// whose threads share an atomic counter instead.
  virtual std::unique_ptr<ChunkDealer> chunk_dealer(long long total, int batch) {
    (void)total;
    (void)batch;
    return nullptr;
  }
};

/// This program's processes: MPI_Init (with threads: MPI_THREAD_FUNNELED, only
/// the main thread talks) on the MPI build, until the object goes.
std::unique_ptr<ProcessGroup> make_process_group(int& argc, char**& argv);

}  // namespace nhgen
