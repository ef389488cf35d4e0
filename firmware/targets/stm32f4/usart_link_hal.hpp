#pragma once
// The firmware core's HAL on USART1: frames in whichever framing the bench speaks, SLCAN or the
// compact binary form (link_codecs.hpp), told apart by the first unit that decodes — a COBS
// packet that passes its CRC or an SLCAN line — and answered in it. The bench chooses the
// framing (`--link slcan|cobs`); one ELF answers both. Heap-free. The frames of a step go out when
// the firmware has nothing left to do (flush()): in the binary framing as one packet.

#include <cstdint>

#include "firmware/core/hal.hpp"
#include "firmware/targets/stm32f4/link_codecs.hpp"

namespace stm32 {

class UsartLinkHal final : public fw::Hal {
 public:
  enum class Framing : std::uint8_t { Unknown, Slcan, Cobs };

  std::uint64_t micros() override;
  bool receive(fw::Frame& out) override;  // the next complete frame, if one has arrived
  bool transmit(const fw::Frame& f) override;  // held until flush()
  void flush();                                 // sends what transmit() held: call before sleeping
  std::uint32_t cycles() override;
  std::uint32_t cyclesPerMicrosecond() override;
  Framing framing() const { return framing_; }
  std::uint32_t badInput() const { return framing_ == Framing::Slcan ? slcan_.badLines() : cobs_.badPackets(); }

 private:
  Framing framing_ = Framing::Unknown;
  SlcanDecoder slcan_;
  CobsDecoder cobs_;
  CobsPacker packet_;  // the frames transmitted since the last flush, binary framing
  char lines_[256];    // the same as SLCAN lines
  int lines_len_ = 0;
};

}  // namespace stm32
