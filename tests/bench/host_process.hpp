#pragma once
// A child process for tests: spawned with posix_spawn, its stderr captured to a file, waited for
// with a deadline (never an unbounded wait), killed on destruction.

#include <sys/types.h>

#include <chrono>
#include <string>
#include <vector>

namespace hil::testing {

class ChildProcess {
 public:
  explicit ChildProcess(const std::vector<std::string>& argv);
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  void signal(int sig) const;
  // The exit status (0–255), 128 + signal when killed by one, or -1 when still running at the deadline.
  int wait(std::chrono::milliseconds timeout);
  std::string stderrText() const;

 private:
  pid_t pid_ = -1;
  bool reaped_ = false;
  std::string err_path_;
};

}  // namespace hil::testing
