// Children (the compiler, the generated simulator) and interrupts.
//
// nhgen runs its children without a shell (posix_spawn), each in its own
// process group, so that a terminal's Ctrl-C reaches nhgen alone and nhgen
// decides what happens: SIGINT, SIGTERM and SIGHUP are taken by one thread
// (sigwait; blocked everywhere else), forwarded to the running child's
// process group, the child is waited for, the temporary outputs are removed,
// and nhgen ends with one line `nhgen: interrupted` and exit status 128 +
// the signal (130 SIGINT, 143 SIGTERM, 129 SIGHUP). A signal sent to nhgen's
// pid alone (not the group) stops the run the same way. nhgen is a child
// subreaper (Linux): what is left of an interrupted child's group (a
// compiler's cc1plus) comes back to nhgen and is killed and reaped before
// nhgen exits, so that no process is left.
//
// While no child runs and nhgen is not inside an output section (see
// OutputSection), the interrupt thread removes the registered temporary paths
// itself and exits at once: symbolic work or a wait for the compile lock is
// not waited for.
#pragma once
#include <exception>
#include <filesystem>
#include <string>
#include <vector>

namespace nhgen {

// Call once at the start of main(), before any other thread exists (threads
// inherit the blocked signals). SIGINT and SIGTERM are taken even when the
// parent ignored them (a background job of a script); SIGHUP only when not
// ignored (nohup).
void install_interrupt_handling();

// Thrown on the main thread once an interrupt was seen; main() prints
// "nhgen: interrupted" and returns exit_status().
class Interrupted : public std::exception {
 public:
  explicit Interrupted(int signal) : signal_(signal) {}
  int signal() const noexcept { return signal_; }
  int exit_status() const noexcept { return 128 + signal_; }
  const char* what() const noexcept override { return "interrupted"; }

 private:
  int signal_;
};

// Throws Interrupted when a signal has come.
void check_interrupt();

// A path (file or folder) removed if nhgen is interrupted, and by the
// destructor unless release()d: temporary outputs.
class TemporaryPath {
 public:
  explicit TemporaryPath(std::filesystem::path p);
  ~TemporaryPath();
  TemporaryPath(const TemporaryPath&) = delete;
  TemporaryPath& operator=(const TemporaryPath&) = delete;
  const std::filesystem::path& path() const { return path_; }
  void release();  // keep it (it was renamed into place)

 private:
  std::filesystem::path path_;
  bool active_ = true;
};

// While one exists an interrupt is deferred (not acted on by the interrupt
// thread) until the section ends, so that a group of file operations (a
// rename that swaps folders) is never cut in the middle. Keep sections short:
// the interrupt thread waits for them at most a few seconds. The destructor
// does not throw: call check_interrupt() after the section.
class OutputSection {
 public:
  OutputSection();
  ~OutputSection();
  OutputSection(const OutputSection&) = delete;
  OutputSection& operator=(const OutputSection&) = delete;
};

struct ChildStatus {
  int exit_code = -1;  // when it exited
  int signal = 0;      // when a signal ended it
  bool ok() const { return signal == 0 && exit_code == 0; }
  std::string describe() const;  // "exit status 1", "killed by signal 11"
};

// Runs argv[0] (searched in PATH when it has no '/') with argv, no shell, in a
// new process group, stdin from /dev/null, stdout and stderr inherited, and
// waits for it. Throws Interrupted when an interrupt came meanwhile (after the
// child's group was signalled and the child waited for) or when SIGINT,
// SIGTERM or SIGHUP ended the child, std::runtime_error when it cannot be
// started.
ChildStatus run_child(const std::vector<std::string>& argv);

// The command line as a user would type it (for messages).
std::string command_line(const std::vector<std::string>& argv);

// The file a command name runs, as a shell finds it: the name itself when it
// holds a '/', else the first directory of $PATH holding it; empty when none does.
std::filesystem::path find_command(const std::string& name);

}  // namespace nhgen
