#include "bench/firmware_process.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <thread>

#include "common/text_file.hpp"

extern char** environ;

namespace hil::bench {

ChildProcess::ChildProcess(const std::vector<std::string>& argv, std::string stderr_path) {
  if (argv.empty()) throw std::runtime_error("no program to start");
  own_err_file_ = stderr_path.empty();
  err_path_ = own_err_file_ ? "/tmp/hil_child_" + std::to_string(::getpid()) + "_" +
                                  std::to_string(reinterpret_cast<std::uintptr_t>(this)) + ".err"
                            : std::move(stderr_path);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 2, err_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, 2, 1);  // its stdout too: the bench's stdout is the report
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  posix_spawnattr_setpgroup(&attr, 0);  // its own process group: whatever it starts goes with it
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP);
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const int rc = posix_spawnp(&pid_, args[0], &actions, &attr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attr);
  if (rc != 0) throw std::runtime_error("cannot start '" + argv[0] + "': " + std::strerror(rc));
}

ChildProcess::~ChildProcess() {
  if (!reaped_) {  // asked first, then told: SIGTERM, a second to exit cleanly, then SIGKILL
    ::kill(-pid_, SIGTERM);
    if (wait(std::chrono::seconds(1)) < 0) {
      ::kill(-pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
    }
  }
  ::kill(-pid_, SIGKILL);  // anything it left behind in its group
  if (own_err_file_) ::unlink(err_path_.c_str());
}

bool ChildProcess::running() { return !reaped_ && wait(std::chrono::milliseconds(0)) < 0; }

void ChildProcess::signal(int sig) const { ::kill(pid_, sig); }

std::string findProgram(const std::string& name) {
  if (name.find('/') != std::string::npos) return name;
  const char* path = std::getenv("PATH");
  std::string dirs = path ? path : "/usr/bin:/bin";
  for (std::size_t at = 0; at <= dirs.size();) {
    const std::size_t end = std::min(dirs.find(':', at), dirs.size());
    const std::string candidate = dirs.substr(at, end - at) + "/" + name;
    if (::access(candidate.c_str(), X_OK) == 0) return candidate;
    at = end + 1;
  }
  return name;
}

int ChildProcess::wait(std::chrono::milliseconds timeout) {
  if (reaped_) return status_;
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    int status = 0;
    const pid_t r = ::waitpid(pid_, &status, WNOHANG);
    if (r == pid_) {
      reaped_ = true;
      status_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      return status_;
    }
    if (std::chrono::steady_clock::now() >= deadline) return -1;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

std::string ChildProcess::stderrText() const { return readTextFile(err_path_).value_or(""); }

}  // namespace hil::bench

namespace hil::bench {

std::vector<std::string> splitCommand(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  bool quoted = false, have = false;
  for (const char c : line) {
    if (c == '"') {
      quoted = !quoted;
      have = true;
    } else if ((c == ' ' || c == '\t') && !quoted) {
      if (have) out.push_back(cur);
      cur.clear();
      have = false;
    } else {
      cur += c;
      have = true;
    }
  }
  if (have) out.push_back(cur);
  return out;
}

}  // namespace hil::bench
