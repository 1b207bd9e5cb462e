#include "build/child_process.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <map>
#include <mutex>
#include <stdexcept>
#include <system_error>
#include <thread>

extern char** environ;

namespace fs = std::filesystem;

namespace nhgen {

namespace {

// Never destroyed: the interrupt thread may still run while main() returns.
struct InterruptState {
  std::mutex mu;
  bool installed = false;
  sigset_t signals;                      // the ones the interrupt thread takes
  int pending = 0;                       // the first signal seen (0: none)
  bool main_handling = false;            // the main thread saw it and is unwinding
  pid_t child_pgid = 0;                  // the running child's process group (0: none)
  int sections = 0;                      // OutputSections alive, plus a running child
  std::map<const TemporaryPath*, fs::path> temporaries;
};

InterruptState& state() {
  static InterruptState* s = new InterruptState;
  return *s;
}

void remove_quietly(const fs::path& p) {
  std::error_code ec;
  fs::remove_all(p, ec);
}

// Takes the first signal, forwards it to the child's group, lets the main
// thread finish what cannot be cut (a section, the child's exit) for up to
// 10 s (5 s more after killing the group), then removes the temporaries and
// exits, unless the main thread has taken over (it exits by itself).
void interrupt_thread() {
  InterruptState& s = state();
  int sig = 0;
  while (sigwait(&s.signals, &sig) != 0) {
  }
  using Clock = std::chrono::steady_clock;
  auto deadline = Clock::now() + std::chrono::seconds(10);
  bool killed = false;
  {
    std::lock_guard<std::mutex> lk(s.mu);
    if (s.pending == 0) s.pending = sig;
    if (s.child_pgid > 0) ::kill(-s.child_pgid, sig);
  }
  for (;;) {
    {
      std::lock_guard<std::mutex> lk(s.mu);
      if (s.sections == 0 && !s.main_handling) break;
      if (Clock::now() > deadline) {
        if (s.child_pgid > 0 && !killed) {
          ::kill(-s.child_pgid, SIGKILL);
          killed = true;
          deadline = Clock::now() + std::chrono::seconds(5);
        } else {
          break;  // the main thread is stuck: act anyway
        }
      }
    }
    const timespec poll{0, 100 * 1000 * 1000};
    if (sigtimedwait(&s.signals, nullptr, &poll) > 0) {  // a second signal: no more patience
      std::lock_guard<std::mutex> lk(s.mu);
      if (s.child_pgid > 0) ::kill(-s.child_pgid, SIGKILL);
      killed = true;
    }
  }
  // holding the lock: nothing new is registered or started from here on
  s.mu.lock();
  if (s.child_pgid > 0) ::kill(-s.child_pgid, SIGKILL);
  for (const auto& [owner, path] : s.temporaries) remove_quietly(path);
  static const char msg[] = "nhgen: interrupted\n";
  [[maybe_unused]] ssize_t w = ::write(2, msg, sizeof msg - 1);
  ::_exit(128 + s.pending);
}

void noop_handler(int) {}

}  // namespace

void install_interrupt_handling() {
  InterruptState& s = state();
  std::lock_guard<std::mutex> lk(s.mu);
  if (s.installed) return;
  s.installed = true;
  sigemptyset(&s.signals);
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) {
    struct sigaction old {};
    sigaction(sig, nullptr, &old);
    if (sig == SIGHUP && old.sa_handler == SIG_IGN) continue;  // nohup
    // a handler (never run: the signal is blocked and taken by sigwait) so
    // that an inherited SIG_IGN does not discard it
    struct sigaction sa {};
    sa.sa_handler = noop_handler;
    sigemptyset(&sa.sa_mask);
    sigaction(sig, &sa, nullptr);
    sigaddset(&s.signals, sig);
  }
  pthread_sigmask(SIG_BLOCK, &s.signals, nullptr);
  // what a child leaves (a compiler's cc1plus when the driver is gone) comes
  // back to nhgen, which reaps it before exiting (run_child)
  prctl(PR_SET_CHILD_SUBREAPER, 1);
  std::thread(interrupt_thread).detach();
}

void check_interrupt() {
  InterruptState& s = state();
  std::lock_guard<std::mutex> lk(s.mu);
  if (s.pending) {
    s.main_handling = true;
    throw Interrupted(s.pending);
  }
}

TemporaryPath::TemporaryPath(fs::path p) : path_(std::move(p)) {
  InterruptState& s = state();
  std::lock_guard<std::mutex> lk(s.mu);
  s.temporaries[this] = path_;
}

TemporaryPath::~TemporaryPath() {
  if (active_) remove_quietly(path_);
  InterruptState& s = state();
  std::lock_guard<std::mutex> lk(s.mu);
  s.temporaries.erase(this);
}

void TemporaryPath::release() {
  InterruptState& s = state();
  std::lock_guard<std::mutex> lk(s.mu);
  s.temporaries.erase(this);
  active_ = false;
}

OutputSection::OutputSection() {
  InterruptState& s = state();
  std::lock_guard<std::mutex> lk(s.mu);
  ++s.sections;
}

OutputSection::~OutputSection() {
  InterruptState& s = state();
  std::lock_guard<std::mutex> lk(s.mu);
  --s.sections;
  if (s.pending) s.main_handling = true;  // the caller checks next
}

std::string ChildStatus::describe() const {
  if (signal) return "killed by signal " + std::to_string(signal) + " (" + strsignal(signal) + ")";
  return "exit status " + std::to_string(exit_code);
}

std::string command_line(const std::vector<std::string>& argv) {
  std::string out;
  for (const auto& a : argv) {
    if (!out.empty()) out += ' ';
    const bool plain = !a.empty() && a.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                                         "0123456789-_=+/.,:@%") == std::string::npos;
    if (plain) {
      out += a;
      continue;
    }
    out += '\'';
    for (char c : a) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    out += '\'';
  }
  return out;
}

ChildStatus run_child(const std::vector<std::string>& argv) {
  if (argv.empty()) throw std::invalid_argument("run_child: no command");
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);

  posix_spawnattr_t attr;
  posix_spawn_file_actions_t actions;
  posix_spawnattr_init(&attr);
  posix_spawn_file_actions_init(&actions);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP | POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
  posix_spawnattr_setpgroup(&attr, 0);  // its own group, led by itself
  sigset_t none, defaults;
  sigemptyset(&none);
  posix_spawnattr_setsigmask(&attr, &none);
  sigemptyset(&defaults);
  for (int sig : {SIGINT, SIGTERM, SIGHUP, SIGPIPE}) sigaddset(&defaults, sig);
  posix_spawnattr_setsigdefault(&attr, &defaults);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);

  InterruptState& s = state();
  pid_t pid = -1;
  int err = 0;
  {
    std::lock_guard<std::mutex> lk(s.mu);
    if (s.pending) {
      s.main_handling = true;
      posix_spawn_file_actions_destroy(&actions);
      posix_spawnattr_destroy(&attr);
      throw Interrupted(s.pending);
    }
    // under the lock: the interrupt thread sees the child as soon as it exists
    err = argv[0].find('/') == std::string::npos
              ? posix_spawnp(&pid, argv[0].c_str(), &actions, &attr, args.data(), environ)
              : posix_spawn(&pid, argv[0].c_str(), &actions, &attr, args.data(), environ);
    if (err == 0) {
      s.child_pgid = pid;
      ++s.sections;
    }
  }
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attr);
  if (err != 0) throw std::runtime_error("cannot run '" + argv[0] + "': " + std::strerror(err));

  int st = 0;
  while (::waitpid(pid, &st, 0) < 0 && errno == EINTR) {
  }
  int pending = 0;
  {
    std::lock_guard<std::mutex> lk(s.mu);
    s.child_pgid = 0;
    --s.sections;
    pending = s.pending;
    if (pending) s.main_handling = true;
  }
  if (pending) {
    // whatever of its group is left (a compiler's own children): killed, and
    // reaped once they come back to nhgen (a subreaper), so that none is left
    const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(5);
    while (::kill(-pid, SIGKILL) == 0 && std::chrono::steady_clock::now() < end) {
      while (::waitpid(-pid, nullptr, WNOHANG) > 0) {
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    throw Interrupted(pending);
  }
  ChildStatus r;
  if (WIFEXITED(st)) r.exit_code = WEXITSTATUS(st);
  if (WIFSIGNALED(st)) r.signal = WTERMSIG(st);
  // the child's group interrupted directly (kill -INT -- -PGID): an interrupt too
  if (r.signal == SIGINT || r.signal == SIGTERM || r.signal == SIGHUP) throw Interrupted(r.signal);
  return r;
}

std::filesystem::path find_command(const std::string& name) {
  namespace fs = std::filesystem;
  if (name.find('/') != std::string::npos) return name;
  const char* path = std::getenv("PATH");
  const std::string dirs = path ? path : "";
  std::error_code ec;
  for (size_t start = 0; start <= dirs.size();) {
    const size_t colon = std::min(dirs.find(':', start), dirs.size());
    const fs::path cand = fs::path(dirs.substr(start, colon - start)) / name;
    if (colon > start && fs::is_regular_file(cand, ec)) return cand;
    start = colon + 1;
  }
  return {};
}

}  // namespace nhgen
