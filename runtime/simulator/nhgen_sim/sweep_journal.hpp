// nhgen simulator: a sweep's samples streamed to disk as chunks finish, and resumed from there.
// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the nhgen authors. MIT licence: free to use, copy, modify and
// distribute, provided this notice is kept; no warranty. Full text: runtime/LICENSE.
#pragma once
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

#include "nhgen/simulator.hpp"
#include "nhgen_sim/sweep.hpp"

namespace nhgen {

/// The journal cannot be used: another sweep's, or unreadable (JournalError::mismatch tells which).
struct JournalError : std::runtime_error {
  bool mismatch;
  JournalError(const std::string& what, bool is_mismatch) : std::runtime_error(what), mismatch(is_mismatch) {}
};

/// A folder of a sweep's finished chunks, so that its samples never have to
/// fit in memory and an interrupted sweep can go on where it stopped:
///   identity                 what the sweep is (model, options, space), one field a line
///   part-<rank>-<tag>.csv    each process appends the chunks it finishes: a chunk's
///                            rows (sample_rows.hpp), then the line "#chunk <k> <rows>"
/// Each chunk is flushed as it is written, so a killed process loses only the
/// chunks its threads were running, and leaves at most a torn record at the end
/// of its own part, which has no closing "#chunk" line and is ignored; a
/// resumed run writes new parts beside the old ones. sweep_samples.csv is assembled from
/// the parts in chunk order at the end, and the folder removed.
class SweepJournal : public SweepSink {
 public:
  SweepJournal(std::filesystem::path dir, std::string identity, const ModelInfo& info, const SweepSpace& space,
               const SweepOptions& opt);
  ~SweepJournal() override;
  SweepJournal(const SweepJournal&) = delete;
  SweepJournal& operator=(const SweepJournal&) = delete;

  /// On one process only (rank 0): with `resume`, reads the journal there (JournalError
  /// when it is another sweep's) and returns the tally of its finished chunks; without,
  /// or when there is none, starts an empty one. `discarded` tells whether an unfinished
  /// journal was thrown away.
  SweepTally prepare(bool resume, bool* discarded = nullptr);
  /// The finished chunks, one byte each (what prepare() found), for the other ranks.
  std::vector<char> finished_chunks() const { return finished_; }
  void set_finished_chunks(std::vector<char> f) { finished_ = std::move(f); }
  long long finished_samples() const;

  /// Opens this process' part (after prepare() on rank 0 has made the folder).
  void open_part(int rank);
  /// Flushes and closes this process' part; false when a write failed.
  bool close_part();

  bool finished(long long chunk) const override;
  void write(long long chunk, long long first_index, const std::vector<SweepSample>& samples) override;

  /// Writes `csv` (atomically) from every part, in chunk order; false when a chunk
  /// is missing or a file cannot be read or written.
  bool assemble(const std::filesystem::path& csv) const;
  /// Removes the folder.
  void remove() const;

  const std::filesystem::path& dir() const noexcept { return dir_; }

 private:
  std::filesystem::path dir_;
  std::string identity_;
  std::string header_;
  SweepSpace space_;
  SweepOptions opt_;
  std::size_t nx_ = 0;
  long long chunk_ = 1, chunks_ = 0;
  std::vector<char> finished_;
  std::FILE* part_ = nullptr;
  std::filesystem::path part_path_;
  bool wrote_ = false;
  bool write_failed_ = false;
  std::mutex mutex_;

  struct Span {
    std::size_t file = 0;
    std::uint64_t offset = 0, length = 0;
  };
  // every complete record of every part: calls found(chunk, span, samples) for the first of each chunk
  template <class Found>
  bool scan(std::vector<std::filesystem::path>& files, Found&& found) const;
};

}  // namespace nhgen
