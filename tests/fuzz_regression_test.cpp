// Replays every input the spec fuzz target found (fuzz/regressions/, see
// fuzz/findings.md) through the same entry point as the target
// (fuzz/fuzz_one.h: parse_system, or parse_expression for '='-prefixed inputs).
// Each input must return or throw nhgen::SpecError / nhgen::WorkLimitError;
// anything else (another exception, a crash, a run past the time limit) fails.
// Each input runs in a forked child so that a crash or a hang fails its own
// test only. Built with AddressSanitizer (the sanitizer tier), the child also
// runs LeakSanitizer before it exits, so that a leak fails too.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "../fuzz/fuzz_one.h"

#if defined(__SANITIZE_ADDRESS__)
#define NHGEN_TEST_LSAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define NHGEN_TEST_LSAN 1
#endif
#endif
#ifdef NHGEN_TEST_LSAN
#include <sanitizer/lsan_interface.h>
#endif

namespace {

namespace fs = std::filesystem;

constexpr int kTimeLimitSeconds = 60;  // generous: the sanitizer tier runs this too

std::vector<std::string> regression_files() {
  std::vector<std::string> files;
  fs::path dir = fs::path(NHGEN_SOURCE_DIR) / "fuzz" / "regressions";
  if (fs::is_directory(dir))
    for (const auto& e : fs::directory_iterator(dir))
      if (e.is_regular_file() && e.path().filename().string()[0] != '.') files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

// Runs one input in a child; returns "" when the outcome is acceptable, else what happened.
std::string replay(const std::string& input) {
  int pipefd[2];
  if (pipe(pipefd) != 0) return "pipe failed";
  pid_t pid = fork();
  if (pid < 0) return "fork failed";
  if (pid == 0) {
    close(pipefd[0]);
    alarm(kTimeLimitSeconds);
    std::string msg;
    int status = 0;
    try {
      nhgen::fuzz::set_fuzz_work_limits();
      nhgen::fuzz::run_one(input);
    } catch (const nhgen::SpecError&) {
    } catch (const nhgen::WorkLimitError&) {
    } catch (const std::exception& e) {
      msg = std::string("uncaught ") + typeid(e).name() + ": " + e.what();
      status = 1;
    } catch (...) {
      msg = "uncaught non-std exception";
      status = 1;
    }
#ifdef NHGEN_TEST_LSAN
    // _exit skips LeakSanitizer's check at exit: run it here (tests/lsan.supp applies).
    if (status == 0 && __lsan_do_recoverable_leak_check() != 0) {
      msg = "memory leaked (LeakSanitizer report above)";
      status = 1;
    }
#endif
    if (!msg.empty()) {
      ssize_t ignored = write(pipefd[1], msg.data(), msg.size());
      (void)ignored;
    }
    _exit(status);
  }
  close(pipefd[1]);
  std::string msg;
  char buf[4096];
  ssize_t n;
  while ((n = read(pipefd[0], buf, sizeof buf)) > 0) msg.append(buf, static_cast<size_t>(n));
  close(pipefd[0]);
  int status = 0;
  if (waitpid(pid, &status, 0) != pid) return "waitpid failed";
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return "";
  if (WIFSIGNALED(status)) {
    if (WTERMSIG(status) == SIGALRM)
      return "did not finish within " + std::to_string(kTimeLimitSeconds) + " s";
    return std::string("killed by signal ") + strsignal(WTERMSIG(status)) + (msg.empty() ? "" : ": " + msg);
  }
  return "exit status " + std::to_string(WEXITSTATUS(status)) + (msg.empty() ? "" : ": " + msg);
}

class FuzzRegression : public ::testing::TestWithParam<std::string> {};

TEST_P(FuzzRegression, ReturnsOrThrowsSpecError) {
  const std::string& path = GetParam();
  std::string outcome = replay(read_file(path));
  EXPECT_EQ(outcome, "") << "fuzz/regressions/" << fs::path(path).filename().string()
                         << " (see fuzz/findings.md)";
}

std::string test_name(const ::testing::TestParamInfo<std::string>& info) {
  std::string name = fs::path(info.param).filename().string();
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return name;
}

INSTANTIATE_TEST_SUITE_P(Inputs, FuzzRegression, ::testing::ValuesIn(regression_files()), test_name);
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(FuzzRegression);

// The replays above are generated from the directory: without it (or with it
// emptied) they would vanish and the suite would pass with nothing run.
// 17 inputs are checked in (fuzz/findings.md); the corpus only grows.
TEST(FuzzRegressionCorpus, IsPresent) {
  const fs::path dir = fs::path(NHGEN_SOURCE_DIR) / "fuzz" / "regressions";
  ASSERT_TRUE(fs::is_directory(dir)) << dir;
  EXPECT_GE(regression_files().size(), 17u) << dir;
}

}  // namespace
