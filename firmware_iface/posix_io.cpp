#include "firmware_iface/posix_io.hpp"

#include <cerrno>
#include <ctime>

#include <poll.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <unistd.h>

namespace hil::fwif::posix {

Wait waitFor(int fd, bool write, std::chrono::microseconds timeout) {
  pollfd p{fd, static_cast<short>(write ? POLLOUT : POLLIN), 0};
  const auto us = timeout.count() < 0 ? 0 : timeout.count();
  timespec ts{static_cast<time_t>(us / 1'000'000), static_cast<long>((us % 1'000'000) * 1000)};
  for (;;) {
    const int n = ppoll(&p, 1, &ts, nullptr);
    if (n < 0 && errno == EINTR) continue;  // ts was not updated; a signal storm could stretch the wait
    if (n < 0) return Wait::Error;
    if (n == 0) return Wait::Timeout;
    if (p.revents & (write ? POLLOUT : POLLIN)) return Wait::Ready;
    if (p.revents & (POLLHUP | POLLERR | POLLNVAL)) return Wait::Hangup;
    return Wait::Ready;
  }
}

std::int64_t realtimeNs() {
  timespec ts{};
  clock_gettime(CLOCK_REALTIME, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

void closeFd(int& fd) {
  if (fd >= 0) ::close(fd);
  fd = -1;
}

IoStatus writeAll(int fd, bool socket, std::string_view bytes, std::chrono::milliseconds timeout, int& last_errno) {
  std::size_t done = 0;
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (done < bytes.size()) {
    const ssize_t n = socket ? ::send(fd, bytes.data() + done, bytes.size() - done, MSG_NOSIGNAL)
                             : ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n > 0) {
      done += static_cast<std::size_t>(n);
      continue;
    }
    if (n < 0 && errno != EAGAIN && errno != EINTR) {
      last_errno = errno;
      // The peer went away: a pty's other side closed (EIO), a socket's peer exited (EPIPE,
      // ECONNRESET) — QEMU after a guest fault, before its EOF is read.
      return errno == EIO || errno == EPIPE || errno == ECONNRESET ? IoStatus::Closed : IoStatus::Error;
    }
    const auto left = timeLeft(deadline);
    if (left.count() <= 0) return IoStatus::Timeout;
    const Wait w = waitFor(fd, true, left);
    if (w == Wait::Timeout) return IoStatus::Timeout;
    if (w == Wait::Hangup) {  // a pty whose other side closed takes writes until it is full, then hangs up
      last_errno = EIO;
      return IoStatus::Closed;
    }
  }
  return IoStatus::Ok;
}

bool isSocket(int fd) {
  struct stat st {};
  return ::fstat(fd, &st) == 0 && S_ISSOCK(st.st_mode);
}

}  // namespace hil::fwif::posix
