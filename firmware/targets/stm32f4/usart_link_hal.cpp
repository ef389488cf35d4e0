#include "firmware/targets/stm32f4/usart_link_hal.hpp"

#include "firmware/targets/stm32f4/board.hpp"
#include "firmware/targets/stm32f4/usart.hpp"

namespace stm32 {

std::uint64_t UsartLinkHal::micros() { return stm32::micros(); }
std::uint32_t UsartLinkHal::cycles() { return stm32::cycles(); }
std::uint32_t UsartLinkHal::cyclesPerMicrosecond() { return kCoreHz / 1000000; }

bool UsartLinkHal::receive(fw::Frame& out) {
  if (framing_ == Framing::Cobs && cobs_.next(out)) return true;  // the rest of the last packet
  std::uint8_t b = 0;
  while (usartRead(b)) {
    // Until one framing has made sense of the bytes, both decoders read them: a COBS packet
    // passing its CRC, or a printable SLCAN line (a frame or a command), decides. Bytes QEMU
    // dropped before the USART was on cost one bad packet or line, never the choice; a COBS
    // stream opens with 0x00, which no SLCAN line holds.
    if (framing_ != Framing::Slcan && cobs_.push(b)) {
      framing_ = Framing::Cobs;
      if (cobs_.next(out)) return true;
      continue;
    }
    if (framing_ == Framing::Cobs) continue;
    const SlcanDecoder::Got got = slcan_.push(b, out);
    if (got == SlcanDecoder::Got::Nothing) continue;
    framing_ = Framing::Slcan;
    if (got == SlcanDecoder::Got::Frame) return true;
    usartWrite("\r", 1);  // an adapter command: acknowledged
  }
  return false;
}

bool UsartLinkHal::transmit(const fw::Frame& f) {
  // Nothing is sent before the bench has spoken (the first SYNC): Unknown never transmits in
  // lockstep; should it, SLCAN is the framing every tool reads.
  if (framing_ == Framing::Cobs) {
    if (!packet_.add(f)) {
      flush();
      packet_.add(f);
    }
  } else {
    if (lines_len_ + kSlcanMaxLine > static_cast<int>(sizeof lines_)) flush();
    lines_len_ += encodeSlcan(f, lines_ + lines_len_);
  }
  return true;
}

void UsartLinkHal::flush() {
  std::uint8_t bytes[CobsPacker::kMaxPacket];
  usartWrite(reinterpret_cast<const char*>(bytes), packet_.finish(bytes));
  usartWrite(lines_, lines_len_);
  lines_len_ = 0;
}

}  // namespace stm32
