#include "bench/firmware_process.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <stdexcept>
#include <thread>

#include "common/text_file.hpp"

extern char** environ;

namespace hil::bench {
namespace {

// The children this process started itself (ChildProcess objects alive). Any other child is an
// orphan it adopted as subreaper: a descendant of a firmware that outlived its parent.
std::set<pid_t>& spawned() {
  static std::set<pid_t> pids;
  return pids;
}

// The children of this process that it did not spawn.
std::vector<pid_t> adoptedChildren() {
  std::vector<pid_t> out;
  for (const ChildEntry& c : childrenOfThisProcess())
    if (!spawned().contains(c.pid)) out.push_back(c.pid);
  return out;
}

// Sets this process's file-size limit, with SIGXFSZ ignored, for as long as it lives: what a
// child spawned meanwhile inherits (posix_spawn has no attribute for either). The bench is
// single-threaded, so nothing of its own is written in between.
class InheritedFileLimit {
 public:
  explicit InheritedFileLimit(std::uint64_t bytes) : on_(bytes > 0) {
    if (!on_) return;
    ::getrlimit(RLIMIT_FSIZE, &old_);
    rlimit lim = old_;
    lim.rlim_cur = std::min<rlim_t>(bytes, old_.rlim_max);
    ::setrlimit(RLIMIT_FSIZE, &lim);
    old_handler_ = ::signal(SIGXFSZ, SIG_IGN);
  }
  ~InheritedFileLimit() {
    if (!on_) return;
    ::setrlimit(RLIMIT_FSIZE, &old_);
    ::signal(SIGXFSZ, old_handler_);
  }
  InheritedFileLimit(const InheritedFileLimit&) = delete;
  InheritedFileLimit& operator=(const InheritedFileLimit&) = delete;

 private:
  bool on_;
  rlimit old_{};
  sighandler_t old_handler_ = SIG_DFL;
};

// A read-write file in the temporary folder that has no name, so that nothing is left behind
// however this process ends (a SIGKILLed worker left one per run before). Throws when there is none.
int unnamedTemporaryFile() {
  const std::string dir = std::filesystem::temp_directory_path().string();
  int fd = ::open(dir.c_str(), O_TMPFILE | O_RDWR | O_CLOEXEC, 0600);
  if (fd >= 0) return fd;
  std::string path = dir + "/hil_child_XXXXXX";  // a file system without O_TMPFILE: named, then unlinked
  fd = ::mkostemp(path.data(), O_CLOEXEC);
  if (fd < 0) throw std::runtime_error("cannot create a file for a program's output in " + dir + ": " + std::strerror(errno));
  ::unlink(path.c_str());
  return fd;
}

}  // namespace

ChildProcess::ChildProcess(const std::vector<std::string>& argv, std::string stderr_path, std::uint64_t max_file_bytes) {
  if (argv.empty()) throw std::runtime_error("no program to start");
  err_path_ = std::move(stderr_path);
  if (err_path_.empty()) err_fd_ = unnamedTemporaryFile();
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (err_fd_ >= 0) posix_spawn_file_actions_adddup2(&actions, err_fd_, 2);
  else posix_spawn_file_actions_addopen(&actions, 2, err_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, 2, 1);  // its stdout too: the bench's stdout is the report
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  posix_spawnattr_setpgroup(&attr, 0);  // its own process group: whatever it starts goes with it
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP);
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  int rc = 0;
  {
    const InheritedFileLimit limit(max_file_bytes);
    rc = posix_spawnp(&pid_, args[0], &actions, &attr, args.data(), environ);
  }
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attr);
  if (rc != 0) {
    if (err_fd_ >= 0) ::close(err_fd_);  // no destructor runs for an object whose constructor threw
    throw std::runtime_error("cannot start '" + argv[0] + "': " + std::strerror(rc));
  }
  // A firmware's descendant that leaves its process group (setsid, a daemon) is reparented to
  // this process instead of init, so that it can still be found and stopped with the run.
  ::prctl(PR_SET_CHILD_SUBREAPER, 1);
  spawned().insert(pid_);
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
  spawned().erase(pid_);
  for (const pid_t orphan : adoptedChildren()) {  // and anything that left the group
    ::kill(orphan, SIGKILL);
    ::waitpid(orphan, nullptr, 0);
  }
  if (err_fd_ >= 0) ::close(err_fd_);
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
      signal_ = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
      status_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + signal_;
      return status_;
    }
    if (std::chrono::steady_clock::now() >= deadline) return -1;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

std::vector<ChildEntry> childrenOfThisProcess() {
  std::vector<ChildEntry> out;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator("/proc", ec)) {
    const std::string name = e.path().filename();
    if (name.empty() || name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream stat(e.path() / "stat");
    std::string line;
    if (!std::getline(stat, line)) continue;
    const std::size_t close = line.rfind(')');  // "pid (comm) state ppid …"; comm may hold spaces
    int ppid = 0;
    char state = 0;
    if (close == std::string::npos || std::sscanf(line.c_str() + close + 1, " %c %d", &state, &ppid) != 2) continue;
    if (ppid == ::getpid()) out.push_back({static_cast<pid_t>(std::stoi(name)), state});
  }
  return out;
}

std::string ChildProcess::howItEnded() const {
  if (signal_ != 0) return "was killed by signal " + std::to_string(signal_) + " (" + ::strsignal(signal_) + ")";
  return "exited with status " + std::to_string(status_);
}

std::string ChildProcess::stderrText() const {
  if (err_fd_ < 0) return readTextFile(err_path_).value_or("");
  std::string text;
  char buf[65536];
  for (off_t at = 0;;) {
    const ssize_t n = ::pread(err_fd_, buf, sizeof buf, at);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return text;
    text.append(buf, static_cast<std::size_t>(n));
    at += n;
  }
}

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
