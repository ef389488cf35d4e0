#pragma once
// A CAN or CAN FD frame as the bench handles it: what SocketCAN's can_frame/canfd_frame carry,
// without the kernel's layout (transports convert at their boundary).

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace hil::fwif {

struct CanFrame {
  std::uint32_t id = 0;     // 11-bit, or 29-bit when extended
  bool extended = false;
  bool rtr = false;         // remote request (classic CAN only)
  bool fd = false;          // CAN FD frame
  bool brs = false;         // FD bit-rate switch
  std::uint8_t len = 0;     // payload bytes: 0–8, or an FD length up to 64
  std::array<std::uint8_t, 64> data{};

  bool operator==(const CanFrame& o) const;
};

// Whether len is a length a frame of this kind can have (FD: 0–8, 12, 16, 20, 24, 32, 48, 64).
bool validLength(std::uint8_t len, bool fd);
// Whether a frame can go on a link at all: a length its kind allows, no RTR on FD, an
// identifier that fits. Transports refuse others (send → IoStatus::Error) instead of packing them.
bool sendable(const CanFrame& f);
// CAN FD's data-length codes: the bytes each of the 16 codes stands for (classic CAN uses 0–8).
inline constexpr std::uint8_t kDlcLengths[16] = {0, 1, 2, 3, 4, 5, 6, 7, 8, 12, 16, 20, 24, 32, 48, 64};
// The smallest data-length code whose length holds `bytes` (15 for anything over 48).
std::uint8_t dlcFor(std::size_t bytes);
// The FD length for a byte count (rounds up to the next FD length).
inline std::uint8_t fdLengthFor(std::size_t bytes) { return kDlcLengths[dlcFor(bytes)]; }

// candump's compact form: "123#DEADBEEF", "12345678#00", "123#R", "123#R4" (remote request
// for 4 bytes), "123##1AABB" (FD, flags nibble).
std::string toCandump(const CanFrame& f);
// Appends bytes in upper-case hex ("DEADBEEF"), or with `separator` before each byte
// (" DE AD BE EF"): the candump, ASC and MCAP writers' one payload encoding.
void appendHex(std::string& out, std::span<const std::uint8_t> bytes, char separator = '\0');
inline std::span<const std::uint8_t> payload(const CanFrame& f) { return {f.data.data(), f.len}; }
std::optional<CanFrame> fromCandump(std::string_view text);

}  // namespace hil::fwif
