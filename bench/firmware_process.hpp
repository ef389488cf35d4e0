#pragma once
// A firmware (or any program) as a child process: spawned with posix_spawn (no shell) in its own
// process group, its stdout and stderr captured to a file, waited for with a deadline (never an
// unbounded wait); on destruction it gets SIGTERM, then SIGKILL a second later, with its group,
// so a run never leaves a firmware behind.

#include <sys/types.h>

#include <chrono>
#include <string>
#include <vector>

namespace hil::bench {

class ChildProcess {
 public:
  // Throws std::runtime_error when the program cannot be started. `stderr_path` empty: a
  // temporary file, removed with the object.
  explicit ChildProcess(const std::vector<std::string>& argv, std::string stderr_path = "");
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  void signal(int sig) const;
  bool running();  // reaps it when it has exited
  // The exit status (0–255), 128 + signal when killed by one, or -1 when still running at the deadline.
  int wait(std::chrono::milliseconds timeout);
  std::string stderrText() const;

 private:
  pid_t pid_ = -1;
  bool reaped_ = false;
  std::string err_path_;
  bool own_err_file_ = true;
  int status_ = -1;
};

// The program `name` would run as: itself when it has a '/', else the first match in PATH.
std::string findProgram(const std::string& name);

// Splits a command line at blanks; "double quotes" keep blanks inside an argument.
std::vector<std::string> splitCommand(const std::string& line);

}  // namespace hil::bench
