#pragma once
// CanFrame ↔ SocketCAN's own byte layout (struct can_frame, 16 bytes; struct canfd_frame,
// 72 bytes), used on AF_CAN sockets and, unchanged, on unix:// datagrams.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>

#include "firmware_iface/can_frame.hpp"

namespace hil::fwif {

inline constexpr std::size_t kClassicMtu = 16;
inline constexpr std::size_t kFdMtu = 72;

// Writes the frame's kernel layout into `out` (at least kFdMtu bytes); returns the size used,
// or 0 for a frame that is not sendable().
std::size_t toKernel(const CanFrame& f, std::span<std::uint8_t> out);
// Reads a 16- or 72-byte kernel frame; nullopt for any other size or an impossible length.
// Error frames (CAN_ERR_FLAG) come back with `error` set.
struct KernelFrame {
  CanFrame frame;
  bool error = false;
};
std::optional<KernelFrame> fromKernel(std::span<const std::uint8_t> bytes);

}  // namespace hil::fwif
