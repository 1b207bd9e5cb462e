// Output folders (docs/simulation.md). Everything a command writes goes into
// a temporary sibling of DIR (.<name>.tmp.<pid>) that replaces DIR when
// complete (an atomic exchange of the two folders, then the old one is
// deleted), so DIR is always either the previous complete set or the new one.
// An existing DIR is replaced only when everything in it is something nhgen
// writes; anything else is refused (exit 2) before anything is written.
#pragma once
#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

#include "build/child_process.h"
#include "emit/units.h"

namespace nhgen {

struct OutputTarget {
  std::filesystem::path final;   // DIR, absolute
  std::filesystem::path parent;  // its folder
  std::string name; // its last component
  std::filesystem::path sibling(const std::string& what) const { return parent / ("." + name + "." + what); }
};

// The absolute DIR of `--out`; refuses "", "/", ".", "..", and a folder that
// holds the current directory.
OutputTarget resolve_output(const std::string& out);

// What nhgen writes: the emitted code (code/), and a run's or a sweep's results.
bool is_leftover(const std::string& name);  // <file>.tmp<pid>, <file>.tmp.<pid>.<n>
bool is_code_file(const std::string& name, const std::vector<EmittedFile>& files);
bool is_run_file(const std::string& name);

// Refuses (exit 2, before anything is written) a DIR that holds anything nhgen
// does not write. code_only: DIR holds emitted code alone (`generate`).
void check_replaceable(const OutputTarget& t, bool code_only, const std::vector<EmittedFile>& files);

// The temporary folder a command writes into; commit() puts it in place of
// DIR (call inside an OutputSection). Removed when not committed.
class StagedOutput {
 public:
  explicit StagedOutput(const OutputTarget& t);
  const std::filesystem::path& dir() const { return temp_.path(); }
  void commit();

 private:
  [[noreturn]] void fail(int err);
  OutputTarget target_;
  TemporaryPath temp_;
};

std::string read_file(const std::string& path);
void write_file(const std::filesystem::path& path, const std::string& text);
// An output path nhgen will not use: exit 2 (main() reports filesystem errors
// as bad input) with this message alone.
class OutputError : public std::filesystem::filesystem_error {
 public:
  OutputError(const std::string& message, const std::filesystem::path& p)
      : std::filesystem::filesystem_error(message, p, std::make_error_code(std::errc::invalid_argument)),
        message_(message) {}
  const char* what() const noexcept override { return message_.c_str(); }

 private:
  std::string message_;
};

// A page nhgen wrote (report.html, analyze --html): its first bytes say so.
bool is_nhgen_page(const std::filesystem::path& path);
// A single file written whole or not at all: into a temporary sibling, then
// renamed over `path` (an interrupt leaves neither half a file nor the sibling).
void write_file_atomically(const std::filesystem::path& path, const std::string& text);
void write_all(const std::filesystem::path& dir, const std::vector<EmittedFile>& files);
// Whether dir holds exactly these files' texts (other files may be there too).
bool same_code(const std::filesystem::path& dir, const std::vector<EmittedFile>& files);
// A hard link, else a copy (another file system).
void link_or_copy(const std::filesystem::path& from, const std::filesystem::path& to);

}  // namespace nhgen
