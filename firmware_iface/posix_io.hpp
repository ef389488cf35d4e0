#pragma once
// Small POSIX helpers shared by the fd-based transports. Internal to firmware_iface/.

#include <chrono>
#include <cstdint>

namespace hil::fwif::posix {

enum class Wait : std::uint8_t { Ready, Timeout, Hangup, Error };

// What is left of a wall-clock deadline (negative once it has passed).
inline std::chrono::microseconds timeLeft(std::chrono::steady_clock::time_point deadline) {
  return std::chrono::duration_cast<std::chrono::microseconds>(deadline - std::chrono::steady_clock::now());
}

// Waits until fd is readable (or writable), the peer hangs up, or the timeout passes.
Wait waitFor(int fd, bool write, std::chrono::microseconds timeout);
std::int64_t realtimeNs();
// Closes fd if it is open and marks it closed (-1).
void closeFd(int& fd);

}  // namespace hil::fwif::posix
