#pragma once
// The firmware core's HAL on the USART, frames as SLCAN (Lawicel ASCII) lines, as the bench's
// slcan:// transport speaks them: "tIIILDD…\r" (11-bit), "TIIIIIIIILDD…\r" (29-bit). Lines that
// are not frames (an adapter's commands) are answered with "\r" and otherwise ignored; a
// malformed line is counted and skipped. Heap-free: one line buffer, one output buffer.

#include <cstdint>

#include "firmware/core/hal.hpp"

namespace stm32 {

class SlcanHal final : public fw::Hal {
 public:
  std::uint64_t micros() override;
  bool receive(fw::Frame& out) override;  // the next complete frame line, if one has arrived
  bool transmit(const fw::Frame& f) override;
  std::uint32_t cycles() override;
  std::uint32_t cyclesPerMicrosecond() override;
  std::uint32_t badLines() const { return bad_lines_; }

 private:
  bool parse(fw::Frame& out);  // the line in line_

  char line_[40];  // the longest frame line: T + 8 + 1 + 16 = 26 characters
  int len_ = 0;
  bool overlong_ = false;
  std::uint32_t bad_lines_ = 0;
};

}  // namespace stm32
