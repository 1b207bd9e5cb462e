// nhgen simulator: the ranks of an MPI job (nhgen_sim/process_group.hpp), for nhgen_simulator_mpi.
// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the nhgen authors. MIT licence: free to use, copy, modify and
// distribute, provided this notice is kept; no warranty. Full text: runtime/LICENSE.
//
// A sweep communicates little: the finished-chunk map of a resumed sweep
// (rank 0 to all, a byte per chunk), a request and a reply per batch of chunks
// (MpiChunkDealer), and each rank's tally at the end (kilobytes, to rank 0). Samples never travel: each rank derives its own from
// (seed, index) and streams them to its own part of the journal. A rank that
// cannot go on where the others wait in a collective aborts the job (MPI_Abort)
// rather than leave them waiting.
#include <mpi.h>

#include <algorithm>
#include <atomic>
#include <climits>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <vector>
#include <cstdio>
#include <cstdlib>
#include <exception>

#include "nhgen_sim/process_group.hpp"

namespace nhgen {

namespace {

// Rank 0 keeps the counter of positions dealt; its own workers take from it
// directly, and its main thread answers the other ranks' requests (tag kAsk:
// how many wanted, 0 = no more; reply kDeal: that many positions, or none when
// all are dealt). The other ranks' main threads keep two chunks per worker
// queued. Only main threads call MPI (MPI_THREAD_FUNNELED).
class MpiChunkDealer : public ChunkDealer {
 public:
  MpiChunkDealer(int rank, int size, long long total, int batch)
      : rank_(rank), size_(size), total_(total), batch_(std::max(1, batch)) {}

  long long next() override {
    if (rank_ == 0) {
      const long long p = counter_.fetch_add(1);
      return p < total_ ? p : -1;
    }
    std::unique_lock<std::mutex> lock(mutex_);
    ready_.wait(lock, [&] { return !queue_.empty() || exhausted_; });
    if (queue_.empty()) return -1;
    const long long p = queue_.front();
    queue_.pop_front();
    return p;
  }

  bool pump() override { return rank_ == 0 ? serve() : refill(); }

  void workers_done() override { done_ = true; }

 private:
  static constexpr int kAsk = 7101, kDeal = 7102;
  const int rank_, size_;
  const long long total_;
  const int batch_;
  std::atomic<long long> counter_{0};  // rank 0
  int told_ = 0;                       // rank 0: ranks that were told there is no more
  std::mutex mutex_;                   // the other ranks: their queue
  std::condition_variable ready_;
  std::deque<long long> queue_;
  bool exhausted_ = false, asking_ = false, finished_ = false;
  std::atomic<bool> done_{false};

  bool serve() {
    for (;;) {
      int waiting = 0;
      MPI_Status st;
      MPI_Iprobe(MPI_ANY_SOURCE, kAsk, MPI_COMM_WORLD, &waiting, &st);
      if (!waiting) break;
      long long want = 0;
      MPI_Recv(&want, 1, MPI_LONG_LONG, st.MPI_SOURCE, kAsk, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      std::vector<long long> give;
      while (static_cast<long long>(give.size()) < want) {
        const long long p = counter_.fetch_add(1);
        if (p >= total_) break;
        give.push_back(p);
      }
      MPI_Send(give.data(), static_cast<int>(give.size()), MPI_LONG_LONG, st.MPI_SOURCE, kDeal, MPI_COMM_WORLD);
      if (give.empty()) ++told_;  // that rank asks no more
    }
    return told_ < size_ - 1;
  }

  bool refill() {
    if (finished_) return false;
    if (asking_) {
      int arrived = 0;
      MPI_Status st;
      MPI_Iprobe(0, kDeal, MPI_COMM_WORLD, &arrived, &st);
      if (!arrived) return true;
      int count = 0;
      MPI_Get_count(&st, MPI_LONG_LONG, &count);
      std::vector<long long> got(static_cast<std::size_t>(count));
      MPI_Recv(got.data(), count, MPI_LONG_LONG, 0, kDeal, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      asking_ = false;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        if (got.empty()) exhausted_ = finished_ = true;
        queue_.insert(queue_.end(), got.begin(), got.end());
      }
      ready_.notify_all();
      if (finished_) return false;
    }
    std::size_t have = 0;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      have = queue_.size();
    }
    // Two chunks per thread queued: the next one is there while a request is on
    // its way (a round trip is a millisecond or two, a chunk at least a few).
    // Workers done (failed): say so, so that rank 0 stops waiting for this rank.
    const std::size_t low = 2 * static_cast<std::size_t>(batch_);
    const long long want = done_ ? 0 : have < low ? static_cast<long long>(low - have) : -1;
    if (want >= 0) {
      MPI_Send(&want, 1, MPI_LONG_LONG, 0, kAsk, MPI_COMM_WORLD);
      asking_ = true;
    }
    return true;
  }
};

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
  std::unique_ptr<ChunkDealer> chunk_dealer(long long total, int batch) override {
    if (size_ == 1) return nullptr;
    return std::make_unique<MpiChunkDealer>(rank_, size_, total, batch);
  }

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
