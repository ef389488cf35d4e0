#pragma once
// A firmware (or any program) as a child process: spawned with posix_spawn (no shell) in its own
// process group, its stdout and stderr captured to a file, waited for with a deadline (never an
// unbounded wait); on destruction it gets SIGTERM, then SIGKILL a second later, with its group,
// so a run never leaves a firmware behind. The bench is its descendants' subreaper: one that
// left the group (setsid) is reparented to the bench and killed with it too.

#include <sys/types.h>

#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

namespace hil::bench {

// What a firmware's output may grow to (bytes): far more than any diagnostic, far less than a disk.
inline constexpr std::uint64_t kFirmwareOutputLimit = 64u << 20;

class ChildProcess {
 public:
  // Throws std::runtime_error when the program cannot be started. `stderr_path` empty: an
  // unnamed temporary file (O_TMPFILE, or unlinked at once), which nothing can leave behind. `max_file_bytes` > 0 caps every file the program
  // writes, its captured output included (RLIMIT_FSIZE, with SIGXFSZ ignored: a write past it
  // fails with EFBIG instead of killing it), so a firmware printing in a loop cannot fill the disk.
  explicit ChildProcess(const std::vector<std::string>& argv, std::string stderr_path = "", std::uint64_t max_file_bytes = 0);
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  void signal(int sig) const;
  bool running();  // reaps it when it has exited
  // The exit status (0–255), 128 + signal when killed by one, or -1 when still running at the deadline.
  int wait(std::chrono::milliseconds timeout);
  // After wait() found it gone: "exited with status N" or "was killed by signal N (its name)".
  std::string howItEnded() const;
  std::string stderrText() const;

 private:
  pid_t pid_ = -1;
  bool reaped_ = false;
  std::string err_path_;  // empty: the output goes to err_fd_, an unnamed temporary file
  int err_fd_ = -1;
  int status_ = -1;
  int signal_ = 0;  // the signal that killed it; 0: it exited
};

// A child of this process as /proc tells it: its pid and state ('Z': a zombie, not yet reaped).
struct ChildEntry {
  pid_t pid;
  char state;
};
std::vector<ChildEntry> childrenOfThisProcess();

// The program `name` would run as: itself when it has a '/', else the first match in PATH.
std::string findProgram(const std::string& name);

// Splits a command line at blanks; "double quotes" keep blanks inside an argument.
std::vector<std::string> splitCommand(const std::string& line);

}  // namespace hil::bench
