// nhgen simulator: output files that appear complete or not at all.
// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the nhgen authors. MIT licence: free to use, copy, modify and
// distribute, provided this notice is kept; no warranty. Full text: runtime/LICENSE.
#pragma once
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <string>
#include <string_view>
#include <system_error>

#include "nhgen_sim/platform.hpp"

namespace nhgen {

/// A file written under a temporary name beside its destination and renamed
/// over it by commit(): a reader (or a crash) never sees half a file. Without
/// commit() the temporary is removed. (Rename is atomic within one file system;
/// no fsync, so it protects against a killed process, not a power cut.)
class AtomicFile {
 public:
  explicit AtomicFile(std::filesystem::path path) : path_(std::move(path)) {
    static std::atomic<unsigned> counter{0};
    tmp_ = path_;
    tmp_ += ".tmp." + std::to_string(process_id()) + "." + std::to_string(counter++);
    file_ = std::fopen(tmp_.string().c_str(), "wb");
    if (file_) std::setvbuf(file_, nullptr, _IOFBF, 1 << 16);
  }
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  ~AtomicFile() {
    if (file_) std::fclose(file_);
    if (!committed_) {
      std::error_code ec;
      std::filesystem::remove(tmp_, ec);
    }
  }

  /// nullptr when the temporary could not be created.
  std::FILE* get() const noexcept { return file_; }
  explicit operator bool() const noexcept { return file_ != nullptr; }
  const std::filesystem::path& path() const noexcept { return path_; }

  /// Closes and renames; false (and nothing at path) when a write, the close or the rename failed.
  bool commit() {
    if (!file_) return false;
    const bool write_ok = std::ferror(file_) == 0;
    const bool close_ok = std::fclose(file_) == 0;
    file_ = nullptr;
    if (!write_ok || !close_ok) return false;
    std::error_code ec;
    std::filesystem::rename(tmp_, path_, ec);  // replaces an existing file, POSIX and Windows
    committed_ = !ec;
    return committed_;
  }

 private:
  std::filesystem::path path_, tmp_;
  std::FILE* file_ = nullptr;
  bool committed_ = false;
};

/// Writes content to path atomically (see AtomicFile).
inline bool write_file_atomic(const std::filesystem::path& path, std::string_view content) {
  AtomicFile f(path);
  if (!f) return false;
  std::fwrite(content.data(), 1, content.size(), f.get());
  return f.commit();
}

}  // namespace nhgen
