// nhgen simulator: the sweep journal (nhgen_sim/sweep_journal.hpp).
// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the nhgen authors. MIT licence: free to use, copy, modify and
// distribute, provided this notice is kept; no warranty. Full text: runtime/LICENSE.
#include "nhgen_sim/sweep_journal.hpp"

#include <algorithm>
#include <chrono>
#include <fstream>
#include <map>
#include <sstream>
#include <string_view>
#include <system_error>

#include "nhgen_sim/atomic_file.hpp"
#include "nhgen_sim/platform.hpp"
#include "nhgen_sim/sample_rows.hpp"

namespace nhgen {

namespace fs = std::filesystem;

namespace {

constexpr const char* kMarker = "#chunk ";

std::string read_all(const fs::path& p, bool& ok) {
  std::ifstream f(p, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  ok = static_cast<bool>(f) || f.eof();
  return s.str();
}

std::vector<fs::path> part_files(const fs::path& dir) {
  std::vector<fs::path> files;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string n = e.path().filename().string();
    if (e.is_regular_file() && n.rfind("part-", 0) == 0 && n.size() > 4 && n.substr(n.size() - 4) == ".csv")
      files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());  // the same order on every process
  return files;
}

}  // namespace

SweepJournal::SweepJournal(fs::path dir, std::string identity, const ModelInfo& info, const SweepSpace& space,
                           const SweepOptions& opt)
    : dir_(std::move(dir)), identity_(std::move(identity)), header_(sample_header(info, space.draws)),
      space_(space), opt_(opt), nx_(info.nx) {
  const long long n = std::max(0LL, opt.samples);
  chunk_ = sweep_chunk_size(n);
  chunks_ = (n + chunk_ - 1) / chunk_;
  finished_.assign(static_cast<std::size_t>(chunks_), 0);
}

SweepJournal::~SweepJournal() {
  if (part_) std::fclose(part_);
}

template <class Found>
bool SweepJournal::scan(std::vector<fs::path>& files, Found&& found) const {
  files = part_files(dir_);
  const std::size_t nd = space_.draws.size();
  const long long n = std::max(0LL, opt_.samples);
  std::vector<char> seen(static_cast<std::size_t>(chunks_), 0);
  std::vector<SweepSample> rows;
  for (std::size_t fi = 0; fi < files.size(); ++fi) {
    std::ifstream f(files[fi], std::ios::binary);  // line by line: a part may be larger than memory
    if (!f) return false;
    std::uint64_t record = 0, pos = 0;  // where the current record's rows began, where the line begins
    rows.clear();
    bool valid = true;
    long long first = -1;
    std::string text;
    while (std::getline(f, text)) {
      if (f.eof()) break;  // a torn last line (no newline): no record ends there
      const std::string_view line(text);
      const std::uint64_t next = pos + text.size() + 1;
      if (line.rfind(kMarker, 0) == 0) {
        long long k = -1, count = -1;
        std::istringstream m{std::string(line.substr(std::strlen(kMarker)))};
        m >> k >> count;
        const bool whole = valid && m && k >= 0 && k < chunks_ && first == k * chunk_ &&
                           count == std::min(n, (k + 1) * chunk_) - k * chunk_ &&
                           count == static_cast<long long>(rows.size());
        if (whole && !seen[static_cast<std::size_t>(k)]) {
          seen[static_cast<std::size_t>(k)] = 1;
          found(k, Span{fi, record, pos - record}, rows);
        }
        record = next;
        rows.clear();
        valid = true;
        first = -1;
      } else if (valid) {
        long long index = -1;
        SweepSample o;
        if (!parse_sample_row(line, nx_, nd, index, o) ||
            (first >= 0 && index != first + static_cast<long long>(rows.size())))
          valid = false;
        else {
          if (first < 0) first = index;
          rows.push_back(o);
        }
      }
      pos = next;
    }
    if (f.bad()) return false;
  }
  return true;
}

SweepTally SweepJournal::prepare(bool resume, bool* discarded) {
  SweepTally tally;
  tally.max_failures = opt_.max_failures;
  std::fill(finished_.begin(), finished_.end(), 0);
  std::error_code ec;
  const fs::path id = dir_ / "identity";
  if (discarded) *discarded = false;
  if (fs::exists(id, ec)) {
    bool ok = false;
    const std::string old = read_all(id, ok);
    if (resume) {
      if (!ok) throw JournalError("cannot read " + id.string(), false);
      if (old != identity_)
        throw JournalError("the unfinished sweep in " + dir_.string() +
                               " is another sweep's (model, options, samples, seed or space differ): "
                               "run without --resume to start over",
                           true);
      std::vector<fs::path> files;
      const bool read = scan(files, [&](long long k, const Span&, const std::vector<SweepSample>& rows) {
        finished_[static_cast<std::size_t>(k)] = 1;
        for (std::size_t j = 0; j < rows.size(); ++j) tally.add(k * chunk_ + static_cast<long long>(j), rows[j]);
      });
      if (!read) throw JournalError("cannot read the parts of " + dir_.string(), false);
      return tally;
    }
    if (discarded) *discarded = !part_files(dir_).empty();
  }
  // start empty, removing only what a journal holds: --journal may name any folder
  std::vector<fs::path> old;
  for (const auto& e : fs::directory_iterator(dir_, ec)) {
    const std::string n = e.path().filename().string();
    const bool ours = n == "identity" || n.rfind("identity.tmp.", 0) == 0 ||
                      (n.rfind("part-", 0) == 0 && e.path().extension() == ".csv");
    if (!ours)
      throw JournalError(dir_.string() + " holds " + n + ", which is not part of a sweep journal: name another folder",
                         true);
    old.push_back(e.path());
  }
  for (const auto& f : old) fs::remove(f, ec);
  ec.clear();
  fs::create_directories(dir_, ec);
  if (ec || !write_file_atomic(id, identity_))
    throw JournalError("cannot write the sweep journal " + dir_.string() + (ec ? ": " + ec.message() : ""), false);
  return tally;
}

long long SweepJournal::finished_samples() const {
  long long s = 0;
  const long long n = std::max(0LL, opt_.samples);
  for (long long k = 0; k < chunks_; ++k)
    if (finished_[static_cast<std::size_t>(k)]) s += std::min(n, (k + 1) * chunk_) - k * chunk_;
  return s;
}

void SweepJournal::open_part(int rank) {
  // unique among ranks (rank), runs (time) and processes of one host (pid)
  const auto tag = std::chrono::system_clock::now().time_since_epoch().count();
  const fs::path p = dir_ / ("part-" + std::to_string(rank) + "-" + std::to_string(tag) + "-" +
                             std::to_string(process_id()) + ".csv");
  part_ = std::fopen(p.string().c_str(), "wb");
  if (!part_) throw JournalError("cannot write " + p.string(), false);
  part_path_ = p;
}

bool SweepJournal::close_part() {
  if (!part_) return !write_failed_;
  const bool ok = std::fflush(part_) == 0 && std::ferror(part_) == 0;
  const bool closed = std::fclose(part_) == 0;
  part_ = nullptr;
  std::error_code ec;
  if (!wrote_) fs::remove(part_path_, ec);  // a rank with nothing to run leaves no part
  return ok && closed && !write_failed_;
}

bool SweepJournal::finished(long long chunk) const {
  return chunk >= 0 && chunk < chunks_ && finished_[static_cast<std::size_t>(chunk)];
}

void SweepJournal::write(long long chunk, long long first_index, const std::vector<SweepSample>& samples) {
  std::string text;
  text.reserve(samples.size() * 160);
  std::vector<double> x0(nx_), draws(space_.draws.size());
  for (std::size_t j = 0; j < samples.size(); ++j) {
    const long long i = first_index + static_cast<long long>(j);
    sample_point(opt_.seed, static_cast<std::uint64_t>(i), space_, x0.data(), draws.data());
    append_sample_row(text, i, x0.data(), nx_, draws.data(), draws.size(), samples[j]);
  }
  text += kMarker + std::to_string(chunk) + " " + std::to_string(samples.size()) + "\n";
  std::lock_guard<std::mutex> lock(mutex_);
  // flushed per chunk: a killed process loses only the chunks its threads were running
  if (!part_ || std::fwrite(text.data(), 1, text.size(), part_) != text.size() || std::fflush(part_) != 0)
    write_failed_ = true;
  wrote_ = true;
}

bool SweepJournal::assemble(const fs::path& csv) const {
  std::vector<fs::path> files;
  std::vector<Span> where(static_cast<std::size_t>(chunks_));
  std::vector<char> have(static_cast<std::size_t>(chunks_), 0);
  if (!scan(files, [&](long long k, const Span& s, const std::vector<SweepSample>&) {
        where[static_cast<std::size_t>(k)] = s;
        have[static_cast<std::size_t>(k)] = 1;
      }))
    return false;
  if (std::find(have.begin(), have.end(), 0) != have.end()) return false;
  AtomicFile out(csv);
  if (!out) return false;
  std::fputs(header_.c_str(), out.get());
  // at most kOpen parts open at once: a sweep resumed many times on many ranks has
  // more parts than a process may open files (chunks alternate between the ranks' parts)
  constexpr std::size_t kOpen = 64;
  std::map<std::size_t, std::ifstream> open;
  std::vector<std::size_t> opened;  // in the order they were opened: the oldest goes first
  std::vector<char> buf;
  for (const Span& s : where) {
    auto it = open.find(s.file);
    if (it == open.end()) {
      if (open.size() >= kOpen) {
        open.erase(opened.front());
        opened.erase(opened.begin());
      }
      it = open.emplace(s.file, std::ifstream(files[s.file], std::ios::binary)).first;
      opened.push_back(s.file);
    }
    std::ifstream& f = it->second;
    buf.resize(static_cast<std::size_t>(s.length));
    f.clear();
    f.seekg(static_cast<std::streamoff>(s.offset));
    if (!f.read(buf.data(), static_cast<std::streamsize>(s.length))) return false;
    if (std::fwrite(buf.data(), 1, buf.size(), out.get()) != buf.size()) return false;
  }
  return out.commit();
}

void SweepJournal::remove() const {
  std::error_code ec;
  for (const auto& f : part_files(dir_)) fs::remove(f, ec);
  fs::remove(dir_ / "identity", ec);
  fs::remove(dir_, ec);  // only when empty: --journal may name a folder that holds more
}

}  // namespace nhgen
