#pragma once
// Small POSIX helpers shared by the fd-based transports. Internal to firmware_iface/.

#include <chrono>
#include <cstdint>
#include <string_view>

#include "firmware_iface/transport.hpp"

namespace hil::fwif::posix {

enum class Wait : std::uint8_t { Ready, Timeout, Hangup, Error };

// What is left of a wall-clock deadline (negative once it has passed).
inline std::chrono::microseconds timeLeft(std::chrono::steady_clock::time_point deadline) {
  return std::chrono::duration_cast<std::chrono::microseconds>(deadline - std::chrono::steady_clock::now());
}

// Waits until fd is readable (or writable), the peer hangs up, or the timeout passes.
Wait waitFor(int fd, bool write, std::chrono::microseconds timeout);
std::int64_t realtimeNs();
// Writes all of `bytes` to a non-blocking fd within `timeout`: Ok, Timeout, Closed (EIO: the
// pty's other side is gone) or Error, with errno in last_errno. A socket (QEMU's chardev) is
// written with MSG_NOSIGNAL, so a peer that went away is an error, not a SIGPIPE.
IoStatus writeAll(int fd, bool socket, std::string_view bytes, std::chrono::milliseconds timeout, int& last_errno);
// Whether fd is a socket (else a tty or pipe, written with write()).
bool isSocket(int fd);
// Closes fd if it is open and marks it closed (-1).
void closeFd(int& fd);

}  // namespace hil::fwif::posix
