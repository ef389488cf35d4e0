#include "firmware_iface/posix_io.hpp"

#include <cerrno>
#include <ctime>

#include <poll.h>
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

}  // namespace hil::fwif::posix
