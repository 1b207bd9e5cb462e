#include "build/output_folder.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <signal.h>
#include <stdio.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <set>
#include <sstream>
#include <system_error>

#include "synthesis/method.h"

namespace fs = std::filesystem;

namespace nhgen {
namespace {

bool contains(const fs::path& outer, const fs::path& inner) {
  auto o = outer.begin(), i = inner.begin();
  for (; o != outer.end(); ++o, ++i)
    if (i == inner.end() || *o != *i) return false;
  return true;
}

// .<name>.tmp.<pid> / .<name>.old.<pid> of an nhgen that no longer runs (killed
// with SIGKILL, or the machine stopped).
void remove_stale(const OutputTarget& t) {
  std::error_code ec;
  if (!fs::is_directory(t.parent, ec)) return;
  const std::string prefix = "." + t.name + ".";
  for (const auto& e : fs::directory_iterator(t.parent, ec)) {
    const std::string n = e.path().filename().string();
    if (n.rfind(prefix, 0) != 0) continue;
    const std::string rest = n.substr(prefix.size());
    for (const char* kind : {"tmp.", "old."}) {
      if (rest.rfind(kind, 0) != 0) continue;
      const std::string pid = rest.substr(4);
      if (pid.empty() || pid.find_first_not_of("0123456789") != std::string::npos) continue;
      const long p = std::strtol(pid.c_str(), nullptr, 10);
      if (p > 0 && ::kill(static_cast<pid_t>(p), 0) != 0 && errno == ESRCH) fs::remove_all(e.path(), ec);
    }
  }
}

}  // namespace

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void write_file(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  out.close();
  if (!out) throw fs::filesystem_error("cannot write", path, std::make_error_code(std::errc::io_error));
}

bool is_nhgen_page(const fs::path& path) {
  std::ifstream f(path, std::ios::binary);
  std::string head(512, '\0');
  f.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<size_t>(f.gcount()));
  return head.rfind("<!DOCTYPE html>", 0) == 0 && head.find("<meta name=\"generator\" content=\"nhgen\">") != std::string::npos;
}

void write_file_atomically(const fs::path& path, const std::string& text) {
  const fs::path target = fs::weakly_canonical(fs::absolute(path));  // through a symbolic link
  if (fs::is_directory(target)) throw fs::filesystem_error("is a folder, not a file", target, std::make_error_code(std::errc::is_a_directory));
  TemporaryPath tmp(target.parent_path() / fmt::format(".{}.tmp.{}", target.filename().string(), ::getpid()));
  OutputSection s;
  write_file(tmp.path(), text);
  fs::rename(tmp.path(), target);
  tmp.release();
}

OutputTarget resolve_output(const std::string& out) {
  if (out.empty()) throw OutputError("the output folder is empty", out);
  fs::path p = fs::weakly_canonical(fs::absolute(out));
  if (p.filename().empty()) p = p.parent_path();
  if (p == p.root_path() || p.filename() == "." || p.filename() == "..")
    throw OutputError(fmt::format("--out {}: not usable as an output folder (nhgen replaces it as a whole)", out), p);
  std::error_code ec;
  const fs::path cwd = fs::weakly_canonical(fs::current_path(ec));
  if (!ec && contains(p, cwd))
    throw OutputError(fmt::format("--out {}: the folder holds the current directory, and nhgen replaces its output "
                                  "folder as a whole: choose another folder", out),
                      p);
  return {p, p.parent_path(), p.filename().string()};
}

bool is_leftover(const std::string& name) {
  const size_t at = name.rfind(".tmp");
  if (at == std::string::npos || at == 0) return false;
  const std::string rest = name.substr(at + 4);
  return rest.find_first_of("0123456789") != std::string::npos &&
         rest.find_first_not_of("0123456789.") == std::string::npos;
}

bool is_code_file(const std::string& name, const std::vector<EmittedFile>& files) {
  static const std::set<std::string> known = {"plant.hpp", "transform.hpp", "controller.hpp", "meta.hpp",
                                              "model.hpp", "main.cpp",      "CMakeLists.txt", "c_api.h",
                                              "c_api.cpp", "python.cpp", "reference.hpp"};
  if (known.count(name) || name.rfind("sim-", 0) == 0 || is_leftover(name)) return true;
  for (const auto& f : files)
    if (f.name == name) return true;
  return false;
}

bool is_run_file(const std::string& name) {
  static const std::set<std::string> known = {"summary.json", "sweep.json", "sweep_samples.csv", "law.txt",
                                              "law.json",     "report.html"};
  if (known.count(name) || is_leftover(name)) return true;
  auto numbered = [&](const char* ext) {
    const std::string e = ext;
    if (name.rfind("run_", 0) != 0 || name.size() <= 4 + e.size() || name.compare(name.size() - e.size(), e.size(), e))
      return false;
    const std::string k = name.substr(4, name.size() - 4 - e.size());
    return k.find_first_not_of("0123456789") == std::string::npos;
  };
  return numbered(".csv") || numbered(".svg");
}

void check_replaceable(const OutputTarget& t, bool code_only, const std::vector<EmittedFile>& files) {
  std::error_code ec;
  const auto st = fs::symlink_status(t.final, ec);
  if (ec || !fs::exists(st)) return;
  if (!fs::is_directory(st)) throw OutputError(fmt::format("--out {}: exists and is not a folder", t.final.string()), t.final);
  auto refuse = [&](const fs::path& what) {
    throw OutputError(fmt::format("--out {}: holds '{}', which nhgen did not write; nhgen replaces its output folder "
                                  "as a whole: choose a new or empty folder, or remove that one",
                                  t.final.string(), fs::relative(what, t.final).generic_string()),
                      t.final);
  };
  // a run folder: run files, code/ with code files, and (at the top) the
  // folders of `run --method all`, one per method, each a run folder
  std::function<void(const fs::path&, bool)> check_run_folder = [&](const fs::path& dir, bool top) {
    for (const auto& e : fs::directory_iterator(dir)) {
      const std::string n = e.path().filename().string();
      if (n == "code" && e.is_directory() && !e.is_symlink()) {
        for (const auto& c : fs::directory_iterator(e.path()))
          if (!is_code_file(c.path().filename().string(), files) || c.is_directory()) refuse(c.path());
      } else if (top && e.is_directory() && !e.is_symlink() && find_method(n)) {
        // a method's folder of `--method all`: nhgen's when it holds its results or its code
        std::error_code ec;
        if (!fs::exists(e.path() / "summary.json", ec) && !fs::exists(e.path() / "sweep.json", ec) &&
            !fs::is_directory(e.path() / "code", ec))
          refuse(e.path());
        check_run_folder(e.path(), false);
      } else if (n == "report.html" && !is_nhgen_page(e.path())) {
        refuse(e.path());
      } else if (!is_run_file(n) || e.is_directory()) {
        refuse(e.path());
      }
    }
  };
  if (!code_only) return check_run_folder(t.final, true);
  for (const auto& e : fs::directory_iterator(t.final))
    if (!is_code_file(e.path().filename().string(), files) || e.is_directory()) refuse(e.path());
}

StagedOutput::StagedOutput(const OutputTarget& t) : target_(t), temp_(t.sibling(fmt::format("tmp.{}", ::getpid()))) {
  OutputSection s;
  remove_stale(t);
  fs::create_directories(t.parent);
  fs::remove_all(temp_.path());
  fs::create_directory(temp_.path());
}

void StagedOutput::commit() {
  const fs::path& tmp = temp_.path();
  const fs::path& dir = target_.final;
  auto no_flags = [](int e) { return e == EINVAL || e == ENOSYS || e == EOPNOTSUPP; };
  for (int attempt = 0; attempt < 5; ++attempt) {
    // DIR missing: in place, unless it appeared meanwhile
    if (::renameat2(AT_FDCWD, tmp.c_str(), AT_FDCWD, dir.c_str(), RENAME_NOREPLACE) == 0) {
      temp_.release();
      return;
    }
    int e = errno;
    if (!no_flags(e)) {
      if (e != EEXIST && e != ENOTEMPTY) fail(e);
      // DIR there: swap the two folders in one step; the old set is then at tmp and goes with it
      if (::renameat2(AT_FDCWD, tmp.c_str(), AT_FDCWD, dir.c_str(), RENAME_EXCHANGE) == 0) {
        std::error_code ec;
        fs::remove_all(tmp, ec);
        return;
      }
      e = errno;
      if (e == ENOENT) continue;  // DIR went meanwhile
      if (!no_flags(e)) fail(e);
    }
    // a file system without renameat2's flags: move the old set away, the new one in
    std::error_code ec;
    if (!fs::exists(dir, ec)) {
      fs::rename(tmp, dir, ec);
      if (!ec) {
        temp_.release();
        return;
      }
      continue;
    }
    TemporaryPath old(target_.sibling(fmt::format("old.{}", ::getpid())));
    fs::remove_all(old.path(), ec);
    fs::rename(dir, old.path(), ec);
    if (ec) continue;
    fs::rename(tmp, dir, ec);
    if (!ec) {
      temp_.release();
      return;  // the old set goes with `old`
    }
    fs::rename(old.path(), dir, ec);  // put the previous set back
  }
  fail(EEXIST);
}

void StagedOutput::fail(int err) {
  throw fs::filesystem_error("cannot put the output folder in place", temp_.path(), target_.final,
                             std::error_code(err, std::generic_category()));
}

void write_all(const fs::path& dir, const std::vector<EmittedFile>& files) {
  OutputSection s;
  fs::create_directories(dir);
  for (const auto& f : files) write_file(dir / f.name, f.text);
}

bool same_code(const fs::path& dir, const std::vector<EmittedFile>& files) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return false;
  for (const auto& f : files)
    if (!fs::exists(dir / f.name, ec) || read_file((dir / f.name).string()) != f.text) return false;
  return true;
}

void link_or_copy(const fs::path& from, const fs::path& to) {
  std::error_code ec;
  fs::remove(to, ec);
  fs::create_hard_link(from, to, ec);
  if (ec) fs::copy_file(from, to, fs::copy_options::overwrite_existing);
}

}  // namespace nhgen
