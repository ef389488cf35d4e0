#pragma once
// A classic CAN frame as the firmware handles it: fixed size, no heap. The firmware packs and
// parses its frames with code generated from robot.dbc (messages.hpp), never with the bench's
// codec.

#include <cstdint>

namespace fw {

struct Frame {
  std::uint32_t id = 0;
  bool extended = false;
  std::uint8_t len = 0;
  std::uint8_t data[8] = {};
};

}  // namespace fw
