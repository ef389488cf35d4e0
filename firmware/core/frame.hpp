#pragma once
// A classic CAN frame as the firmware handles it: fixed size, no heap. The firmware packs and
// parses its frames with its own code written against robot.dbc, never with the bench's codec.

#include <cstdint>

namespace fw {

struct Frame {
  std::uint32_t id = 0;
  bool extended = false;
  std::uint8_t len = 0;
  std::uint8_t data[8] = {};
};

// Little-endian (DBC Intel) field access on a frame's payload.
inline std::uint64_t readLe(const Frame& f, int start_bit, int length) {
  std::uint64_t w = 0;
  for (int i = 0; i < 8; ++i) w |= static_cast<std::uint64_t>(f.data[i]) << (8 * i);
  const std::uint64_t mask = length >= 64 ? ~0ULL : (1ULL << length) - 1;
  return (w >> start_bit) & mask;
}

inline void writeLe(Frame& f, int start_bit, int length, std::uint64_t value) {
  std::uint64_t w = 0;
  for (int i = 0; i < 8; ++i) w |= static_cast<std::uint64_t>(f.data[i]) << (8 * i);
  const std::uint64_t mask = length >= 64 ? ~0ULL : (1ULL << length) - 1;
  w = (w & ~(mask << start_bit)) | ((value & mask) << start_bit);
  for (int i = 0; i < 8; ++i) f.data[i] = static_cast<std::uint8_t>(w >> (8 * i));
}

}  // namespace fw
